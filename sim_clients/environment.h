#pragma once
// The one interface a robot client drives, whatever simulates the robot: reset to a task and an
// initial state, observe, apply one action and learn what was applied, hold, and the outcome.
// Bindings (mujoco_arm/arm_environment.h, planar_nav/nav_environment.h) know neither DDS, nor
// models, nor datasets; a client records what goes in and out on its own side.
//
//   std::unique_ptr<Environment> env = MakeArmEnvironment("arm7", "spatial");
//   env->Reset({.task = 3, .trial = 0});
//   while (!env->Done()) { env->Observe(&obs); env->Apply(action); }
//   EpisodeOutcome o = env->Outcome();

#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace anyact::sim {

// Which episode to run: a task of the environment's suite (or split) and its initial state.
struct EpisodeSpec {
  int task = 0;   // arm: task id in the suite (0..9); navigation: episode index in the split
  int trial = 0;  // arm: initial state index (0..49); navigation: unused
};

struct EnvObservation {
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;    // height x width x 3, row-major, top row first
  std::vector<float> proprio;  // the spec's proprio_dim values (empty for navigation)
  std::string instruction;
  // Named state for datasets only, never sent to the policy (arms: LIBERO's ee_pos, ee_ori,
  // gripper_states, joint_states); the same keys and widths at every step of an episode.
  std::map<std::string, std::vector<float>> low_dim;
};

struct StepResult {
  std::vector<float> applied;  // the action after clipping / rounding, as the robot executed it
  bool done = false;           // the episode ended with this step
};

struct EpisodeOutcome {
  bool success = false;
  int steps = 0;                                        // actions applied, holds included
  std::string task;                                     // the task's (or episode's) name
  std::vector<std::pair<std::string, double>> metrics;  // e.g. navigation's NE, SPL, nDTW
};

class Environment {
 public:
  virtual ~Environment() = default;
  // The number of tasks (navigation: episodes) Reset accepts.
  virtual int NumTasks() const = 0;
  // Starts an episode. Throws core::ConfigError naming the field for a task or trial out of range.
  virtual void Reset(const EpisodeSpec& episode) = 0;
  virtual void Observe(EnvObservation* out) = 0;
  // One control period with `action` in the robot's own action space (arms: values in [-1, 1];
  // navigation: one value, the action id). A wrong size or a non-finite value holds instead.
  virtual StepResult Apply(std::span<const float> action) = 0;
  // One control period of the safe hold: arms keep their pose and gripper, navigation stays put.
  virtual StepResult Hold() = 0;
  virtual bool Done() const = 0;
  virtual EpisodeOutcome Outcome() const = 0;
  // A hash of the simulator's exact state, for determinism checks.
  virtual uint64_t StateHash() const = 0;
  // The privileged expert's next action for the current state, in the robot's action space, to
  // record demos with (`anyact datagen robot`). False where the binding has no expert.
  virtual bool ExpertAction(std::vector<float>* action) {
    (void)action;
    return false;
  }
};

}  // namespace anyact::sim
