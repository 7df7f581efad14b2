#include "embodiments/robots.h"

#include "core/error.h"
#include "sim_clients/mujoco_arm/arm_environment.h"
#include "sim_clients/planar_nav/nav_environment.h"

namespace anyact::embodiments {

std::unique_ptr<sim::Environment> MakeEnvironment(const sdk::EmbodimentSpec& spec,
                                                  const RobotOptions& o) {
  switch (spec.kind) {
    case sdk::EmbodimentKind::kArm:
      return sim::arm::MakeArmEnvironment(
          spec.name, o.suite.empty() ? "spatial" : o.suite,
          {.image_size = spec.camera.width, .max_steps = o.max_steps});
    case sdk::EmbodimentKind::kNavigation: {
      const std::string split = o.suite.empty() ? "val_unseen" : o.suite;
      sim::nav::NavEnvironmentOptions no;
      no.image_size = spec.camera.width;
      if (o.max_steps > 0) no.max_steps = o.max_steps;
      no.stop_at_oracle_success = o.oracle_stop;
      return sim::nav::MakeNavEnvironment(
          sim::nav::LoadOrGenerateSplit(o.nav_episodes, split, o.nav_scale), no);
    }
    case sdk::EmbodimentKind::kVideoOnly:
      break;
  }
  throw core::ConfigError("command line", "--embodiment", spec.name,
                          "is a video-only embodiment: it has no actions to run");
}

std::vector<sim::EpisodeSpec> EpisodeList(const sdk::EmbodimentSpec& spec,
                                          const sim::Environment& env,
                                          const std::vector<int>& tasks, int trials) {
  if (trials < 1)
    throw core::ConfigError("command line", "--trials", std::to_string(trials),
                            "must be at least 1");
  std::vector<sim::EpisodeSpec> out;
  for (int t : tasks) {
    if (t < 0 || t >= env.NumTasks())
      throw core::ConfigError("command line", "--tasks", std::to_string(t),
                              "must be in 0.." + std::to_string(env.NumTasks() - 1));
  }
  if (spec.discrete()) {
    // Navigation episodes are their own initial states: --trials counts episodes.
    if (!tasks.empty()) {
      for (int t : tasks) out.push_back({.task = t, .trial = 0});
    } else {
      for (int i = 0; i < std::min(trials, env.NumTasks()); ++i) out.push_back({.task = i});
    }
    return out;
  }
  std::vector<int> ids = tasks;
  if (ids.empty())
    for (int i = 0; i < env.NumTasks(); ++i) ids.push_back(i);
  for (int trial = 0; trial < trials; ++trial)
    for (int t : ids) out.push_back({.task = t, .trial = trial});
  return out;
}

}  // namespace anyact::embodiments
