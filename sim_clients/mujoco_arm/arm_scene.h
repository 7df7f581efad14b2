#pragma once
// A task's scene on one embodiment: the robot, the task's objects and regions, the fixed
// initial states (the same object layout for every embodiment), and LIBERO's goal check.

#include <array>
#include <cstdint>
#include <string>

#include "sim_clients/mujoco_arm/arm_robot.h"
#include "sim_clients/mujoco_arm/task.h"

namespace anyact::sim::arm {

class ArmScene {
 public:
  ArmScene(const ArmDesign& design, const TaskSpec& task);

  // Robot home, objects in initial state `index` (evaluation 0..kInitialStatesPerTask-1, demos
  // from kDemoStateBase): sampled from the placement regions with a seed of suite, task and index
  // alone, so fixed and shared by arms.
  void Reset(int index);
  bool Holds(const Predicate& p) const;
  bool Success() const;  // every atom of the goal

  // Privileged state for the scripted expert. Names are the MJCF's; unknown ones throw
  // core::ConfigError naming the task.
  int Body(const std::string& name) const;
  int Site(const std::string& name) const;
  int Joint(const std::string& name) const;
  const SceneObject& Object(const std::string& name) const;
  bool IsObject(const std::string& name) const;
  std::array<double, 3> BodyPosition(int body) const;
  double BodyYaw(int body) const;
  std::array<double, 3> SitePosition(int site) const;
  std::array<double, 3> SiteSize(int site) const;

  // FNV-1a over qpos and qvel: two runs that agree bit for bit have the same hash.
  uint64_t StateHash() const;

  ArmRobot& robot() { return robot_; }
  const ArmRobot& robot() const { return robot_; }
  const TaskSpec& task() const { return task_; }

 private:
  void Place(const TaskObject& t, const Placement& p, uint64_t* rng);

  TaskSpec task_;
  ArmRobot robot_;
};

// The MJCF of the task's objects and table regions (inserted into the scene's worldbody).
std::string TaskObjectsXml(const TaskSpec& task);

}  // namespace anyact::sim::arm
