#pragma once
// The simulated robots a client can run, by embodiment: the environment binding its spec's kind
// calls for (MuJoCo arm suites or Box2D navigation splits), with the episode list to run.
//
//   auto env = MakeEnvironment(spec, {.suite = "spatial"});

#include <memory>
#include <string>
#include <vector>

#include "embodiments/sdk/embodiment_spec.h"
#include "sim_clients/environment.h"

namespace anyact::embodiments {

struct RobotOptions {
  std::string suite;         // arms: spatial, object, goal, long; navigation: a split name
  std::string nav_episodes;  // navigation: a `datagen nav-episodes` folder ("" generates)
  double nav_scale = 0.002;  // navigation, generated: share of R2R's episode counts
  int max_steps = 0;         // 0: the suite's (or VLN-CE's) limit
  bool oracle_stop = false;  // navigation: UniVLA's protocol (stop at oracle success)
};

// Throws core::ConfigError naming the key for a robot that cannot be simulated (video only), a
// suite or split it does not have.
std::unique_ptr<sim::Environment> MakeEnvironment(const sdk::EmbodimentSpec& spec,
                                                  const RobotOptions& options);

// The episodes of `--tasks` (empty: all) x `--trials` (arms: initial states 0..trials-1;
// navigation: the first `trials` episodes when no tasks are given).
std::vector<sim::EpisodeSpec> EpisodeList(const sdk::EmbodimentSpec& spec,
                                          const sim::Environment& env,
                                          const std::vector<int>& tasks, int trials);

}  // namespace anyact::embodiments
