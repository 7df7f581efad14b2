#pragma once
// R2R-style episodes: a start pose, a goal, the reference (shortest) path, three instructions per
// path, and the expert's actions and locations; split into train, val_seen (the same houses,
// new paths) and val_unseen (houses never seen in training), sized like VLN-CE's R2R.

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "sim_clients/planar_nav/geometry.h"
#include "sim_clients/planar_nav/world.h"

namespace anyact::sim::nav {

struct Episode {
  uint64_t episode_id = 0;
  uint64_t trajectory_id = 0;  // the path; its three instructions are three episodes
  uint64_t house_seed = 0;     // the scene: GenerateFloorPlan(house_seed)
  Pose start;
  Vec2 goal;
  double geodesic_distance = 0;      // metres, start to goal
  std::vector<Vec2> reference_path;  // the shortest path's corners, start and goal included
  std::string instruction;
};

// The expert's rollout for an episode (VLN-CE's {split}_gt.json entry).
struct GroundTruth {
  std::vector<Action> actions;  // ends with STOP
  std::vector<Vec2> locations;  // the start, then one per action
  int forward_steps = 0;
};

struct SplitSpec {
  std::string name;
  int episodes = 0;
  uint64_t seed = 0;             // path sampling
  std::vector<uint64_t> houses;  // house seeds
  double min_distance = 5.0;     // metres of geodesic start-goal distance, as R2R's paths
  double max_distance = 25.0;
  uint64_t id_base = 0;  // episode and trajectory ids are id_base + 1.., apart across splits
};

struct Split {
  std::string name;
  std::vector<Episode> episodes;
  std::map<uint64_t, GroundTruth> ground_truth;  // by episode id
  int paths = 0;
  int rejected_paths = 0;  // the expert failed: dropped, as OpenVLA drops failed demos
};

// train 10,819 and val_seen 778 episodes over 61 houses, val_unseen 1,839 over 11 other houses;
// `scale` multiplies the episode counts (and keeps at least one path per split).
std::vector<SplitSpec> DefaultSplits(double scale = 1.0);

// Samples paths, runs the expert on each, writes three instructions per path. `progress` is
// called with (paths done, paths wanted).
Split GenerateSplit(const SplitSpec& spec, const std::function<void(int, int)>& progress = nullptr);

}  // namespace anyact::sim::nav
