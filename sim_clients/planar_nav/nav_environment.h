#pragma once
// The navigation simulator behind sim::Environment: the episodes of one split, VLN-CE's actions
// and step limit, the egocentric camera, and the VLN-CE metrics computed exactly as Evaluator
// computes them (optionally under UniVLA's protocol: the episode also ends at oracle success).
//
//   const Split split = LoadOrGenerateSplit("", "val_unseen", 0.01);
//   std::unique_ptr<sim::Environment> env = MakeNavEnvironment(split);
//   env->Reset({.task = 0});
//   sim::EnvObservation obs;
//   while (!env->Done()) {
//     env->Observe(&obs);
//     env->Apply(std::vector<float>{1});  // MOVE_FORWARD
//   }
//   const sim::EpisodeOutcome o = env->Outcome();  // o.metrics: ne, sr, osr, tl, spl, ndtw, sdtw

#include <memory>
#include <string>

#include "sim_clients/environment.h"
#include "sim_clients/planar_nav/episodes.h"

namespace anyact::sim::nav {

struct NavEnvironmentOptions {
  int image_size = 128;                 // pixels, square camera frames
  int max_steps = 500;                  // actions per episode, holds included (VLN-CE's limit)
  bool stop_at_oracle_success = false;  // UniVLA's protocol
};

// Reset's task is the episode's index in the split; its trial must be 0. Apply takes one value,
// the action id (Action), rounded to the nearest integer; anything else holds. A hold does not
// move and counts as a step, and its `applied` is empty: no action of the space was executed.
// Once an episode is done, Apply and Hold do nothing and return done with an empty `applied`.
// Houses are built on first use and kept. Throws core::ConfigError for bad options, and
// core::RuntimeError for an episode without ground truth.
std::unique_ptr<sim::Environment> MakeNavEnvironment(Split split,
                                                     const NavEnvironmentOptions& options = {});

// ReadSplit(episodes_dir, split) when episodes_dir is given, else GenerateSplit of that split of
// DefaultSplits(scale). Throws core::ConfigError naming "--nav" and the known names for an unknown
// split. Cheap enough for a client's start-up: val_unseen takes about 0.03 s at scale 0.002,
// 0.05 s at 0.01 and 0.7 s at full size (1,839 episodes) on one loaded core.
Split LoadOrGenerateSplit(const std::string& episodes_dir, const std::string& split, double scale);

}  // namespace anyact::sim::nav
