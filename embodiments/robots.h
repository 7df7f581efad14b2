#pragma once
// The robots a client can run, by embodiment: a robot folder's own binding where it registered
// one (robot_binding.h), else the binding its spec's kind calls for (MuJoCo arm suites or Box2D
// navigation splits), with the episode list to run.
//
//   auto env = MakeEnvironment(spec, {.suite = "spatial"});
//   auto decoder = BindDecoder(spec, LoadTorchDecoder(models, spec));

#include <memory>
#include <string>
#include <vector>

#include "embodiments/robot_binding.h"
#include "embodiments/sdk/decoder.h"
#include "embodiments/sdk/embodiment_spec.h"
#include "sim_clients/environment.h"

namespace anyact::embodiments {

// Throws core::ConfigError naming the key for a robot that cannot be run (video only, or kind
// other without a registered binding), a suite or split it does not have.
std::unique_ptr<sim::Environment> MakeEnvironment(const sdk::EmbodimentSpec& spec,
                                                  const RobotOptions& options);

// The learned decoder with the robot's own adapt_chunk applied to every chunk (as it is when the
// robot's binding has none).
std::unique_ptr<sdk::Decoder> BindDecoder(const sdk::EmbodimentSpec& spec,
                                          std::unique_ptr<sdk::Decoder> learned);

// Names of the robots with a binding of their own, sorted.
std::vector<std::string> RegisteredRobots();

// The episodes of `--tasks` (empty: all) x `--trials` (tasks: initial states 0..trials-1;
// navigation: the first `trials` episodes when no tasks are given).
std::vector<sim::EpisodeSpec> EpisodeList(const sdk::EmbodimentSpec& spec,
                                          const sim::Environment& env,
                                          const std::vector<int>& tasks, int trials);

}  // namespace anyact::embodiments
