#pragma once
// What a robot's own folder brings beside its spec.yaml (embodiments/template/ is the copy-me
// example): how to make its environment (a simulator binding or a real robot's driver, behind
// sim::Environment) and, optionally, what it does to each chunk its learned decoder returns
// before the runner ensembles and executes it. No DDS, threads, locks or clocks: the SDK's runner
// owns those. A folder registers with one line in embodiments/CMakeLists.txt, anyact_robot(NAME),
// and defines its binding with the macro below:
//
//   ANYACT_ROBOT_BINDING(my_robot) {
//     return {.environment = [](const auto& spec, const auto& options) { ... }};
//   }

#include <functional>
#include <memory>
#include <string>

#include "embodiments/sdk/decoder.h"
#include "embodiments/sdk/embodiment_spec.h"
#include "sim_clients/environment.h"

namespace anyact::embodiments {

// What a client asks of a robot's environment: which episodes and how they end.
struct RobotOptions {
  std::string suite;  // tasks: a suite (arms: spatial, object, goal, long); navigation: a split
  std::string nav_episodes;  // navigation: a `datagen nav-episodes` folder ("" generates)
  double nav_scale = 0.002;  // navigation, generated: share of R2R's episode counts
  int max_steps = 0;         // 0: the robot's own limit (the suite's, VLN-CE's, the spec's)
  bool oracle_stop = false;  // navigation: UniVLA's protocol (stop at oracle success)
};

struct RobotBinding {
  // Throws core::ConfigError naming the option for a suite, split or option it cannot run.
  std::function<std::unique_ptr<sim::Environment>(const sdk::EmbodimentSpec&, const RobotOptions&)>
      environment;
  // Null: chunks are executed as decoded (already mapped into the spec's ranges).
  std::function<void(const sdk::EmbodimentSpec&, sdk::ActionChunk&)> adapt_chunk;
};

}  // namespace anyact::embodiments

#define ANYACT_ROBOT_BINDING(name)            \
  namespace anyact::embodiments::registered { \
  RobotBinding Robot_##name();                \
  }                                           \
  anyact::embodiments::RobotBinding anyact::embodiments::registered::Robot_##name()
