#include "sim_clients/mujoco_arm/suites.h"

#include <cmath>
#include <map>

#include "core/error.h"

namespace anyact::sim::arm {

const std::vector<std::string>& SuiteNames() {
  static const std::vector<std::string> names = {"spatial", "object", "goal", "long"};
  return names;
}

const std::vector<TaskSpec>& Suite(const std::string& name, const std::string& key) {
  // One line per suite registers it.
  static const std::map<std::string, std::vector<TaskSpec>> suites = {
      {"spatial", SpatialSuite()},
      {"object", ObjectSuite()},
      {"goal", GoalSuite()},
      {"long", LongSuite()},
  };
  const auto it = suites.find(name);
  if (it == suites.end()) {
    throw core::ConfigError("arm suites", key, name,
                            "not a suite; known: spatial, object, goal, long");
  }
  return it->second;
}

const TaskSpec& Task(const std::string& suite, int id) {
  const std::vector<TaskSpec>& tasks = Suite(suite);
  if (id < 0 || id >= static_cast<int>(tasks.size())) {
    throw core::ConfigError("arm suites", "--task", std::to_string(id),
                            "suite " + suite + " has tasks 0.." + std::to_string(tasks.size() - 1));
  }
  return tasks[id];
}

int MaxSteps20Hz(const std::string& suite) {
  static const std::map<std::string, int> limits = {
      {"spatial", 220}, {"object", 280}, {"goal", 300}, {"long", 520}};
  const auto it = limits.find(suite);
  if (it == limits.end()) throw core::ConfigError("arm suites", "suite", suite, "not a suite");
  return it->second;
}

int StepLimit(const std::string& suite, double control_rate_hz) {
  return static_cast<int>(std::lround(MaxSteps20Hz(suite) * control_rate_hz / 20.0)) + kSettleSteps;
}

}  // namespace anyact::sim::arm
