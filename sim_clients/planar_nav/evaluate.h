#pragma once
// Runs an agent on R2R-style episodes and scores it with the VLN-CE metrics, in two protocols:
// VLN-CE's (the episode ends at STOP or after 500 steps) and UniVLA's (it also ends as soon as
// the agent is within the success radius: oracle success), reported separately.

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sim_clients/planar_nav/episodes.h"
#include "sim_clients/planar_nav/expert.h"
#include "sim_clients/planar_nav/geodesic.h"
#include "sim_clients/planar_nav/house.h"
#include "sim_clients/planar_nav/metrics.h"

namespace anyact::sim::nav {

// An agent: the next action from the pose and the step index (blind baselines ignore the pose).
using Agent = std::function<Action(const Pose& pose, int step)>;

// VLN-CE's RandomAgent: STOP 0.02, FORWARD 0.68, LEFT 0.15, RIGHT 0.15 (seeded).
Agent RandomAgent(uint64_t seed);
// Forward-only: 37 forward steps (R2R's mean oracle path of 9.27 m), then STOP.
Agent ForwardOnlyAgent();

// R2R's "last landmark" shortcut, as a diagnostic: the furniture the instruction names last (by
// its name or one of the grammar's synonyms, whole words), its instance nearest to `start` by
// geodesic distance, and a free point next to it. nullopt when no furniture is named. An
// instruction this solves asks for no more than finding that one object.
std::optional<Vec2> LastNamedObject(const NavGraph& graph, const std::string& instruction,
                                    Vec2 start);

struct EvalParams {
  int max_steps = 500;
  bool stop_at_oracle_success = false;  // UniVLA's protocol
  MetricsParams metrics;
};

// What an episode did, as scored: p_0..p_T (after the protocol's cut), each one's geodesic
// distance to the goal, and whether the agent called STOP.
struct Trajectory {
  std::vector<Vec2> positions;
  std::vector<double> geodesic;
  bool stop_called = false;
};

// Houses are built once and shared by the episodes that use them.
class Evaluator {
 public:
  explicit Evaluator(const EvalParams& params = {}) : params_(params) {}
  // Scores `agent` on one episode; nullptr runs the shortest-path expert. `trajectory`, when
  // given, receives what was scored.
  EpisodeMetrics Run(const Episode& episode, const GroundTruth& gt, const Agent* agent,
                     Trajectory* trajectory = nullptr);
  // The expert's path to LastNamedObject instead of the goal (it stops at once when the
  // instruction names no furniture), scored against the episode's goal.
  EpisodeMetrics RunLastNamedObject(const Episode& episode, const GroundTruth& gt,
                                    Trajectory* trajectory = nullptr);
  // The expert's moves over the episodes Run gave it so far.
  const ActionMix& expert_mix() const { return expert_mix_; }

 private:
  House& HouseOf(uint64_t seed);
  EpisodeMetrics Score(EpisodeInput in, Trajectory* trajectory) const;
  EvalParams params_;
  std::map<uint64_t, std::shared_ptr<House>> houses_;
  ActionMix expert_mix_;
};

}  // namespace anyact::sim::nav
