#pragma once
// The four LIBERO-like suites, ten tasks each, and their step limits.

#include <string>
#include <vector>

#include "sim_clients/mujoco_arm/task.h"

namespace anyact::sim::arm {

std::vector<TaskSpec> SpatialSuite();
std::vector<TaskSpec> ObjectSuite();
std::vector<TaskSpec> GoalSuite();
std::vector<TaskSpec> LongSuite();

// "spatial", "object", "goal", "long".
const std::vector<std::string>& SuiteNames();
// Throws core::ConfigError naming `key` for an unknown suite or a task id out of range.
const std::vector<TaskSpec>& Suite(const std::string& name, const std::string& key = "--suite");
const TaskSpec& Task(const std::string& suite, int id);

// LIBERO's (OpenVLA protocol) step limits at 20 Hz: Spatial 220, Object 280, Goal 300, Long 520.
int MaxSteps20Hz(const std::string& suite);
// The same wall-clock budget at another control rate, plus LIBERO's 10 settle steps.
int StepLimit(const std::string& suite, double control_rate_hz);
inline constexpr int kSettleSteps = 10;
// Evaluation scores on initial states 0..49 of each task, as LIBERO does on its 50 fixed ones.
inline constexpr int kInitialStatesPerTask = 50;
// Demonstrations start from states kDemoStateBase.. of the same sampler: the same distribution,
// never an evaluation state.
inline constexpr int kDemoStateBase = 1000;
inline constexpr int kDemoStatesPerTask = 1000;

}  // namespace anyact::sim::arm
