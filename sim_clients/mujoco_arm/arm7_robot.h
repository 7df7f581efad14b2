#pragma once
// The 7-DoF arm driven with LIBERO's action convention at 20 Hz: a 7-D action in [-1, 1], delta
// end-effector position scaled to +-0.05 m, delta rotation (axis-angle) to +-0.5 rad, and the
// gripper (-1 open, +1 closed). Each action sets a target pose relative to the current one, as
// robosuite's OSC_POSE does, which the damped-least-squares controller tracks for one control
// period of physics.

#include <array>
#include <string>
#include <vector>

#include "core/status.h"
#include "sim_clients/mujoco_arm/ik_controller.h"
#include "sim_clients/mujoco_arm/mujoco_model.h"

namespace anyact::sim::arm {

inline constexpr int kArm7ActionDim = 7;
using Arm7Action = std::array<double, kArm7ActionDim>;

struct Arm7Params {
  double position_scale = 0.05;  // metres per unit action
  double rotation_scale = 0.5;   // radians per unit action
  double control_rate_hz = 20;
  double finger_open = 0.04;  // metres of each finger's slide
};

class Arm7Robot {
 public:
  // `objects` is MJCF for the scene's objects (see Arm7Xml).
  explicit Arm7Robot(const std::string& objects = "", const Arm7Params& params = {});

  void Reset();  // home pose, gripper open
  // Applies one action for one control period. Values are clipped to [-1, 1]; a non-finite value
  // holds the pose and returns an error (nothing is sent). `sent` gets the clipped action.
  core::Status Step(const Arm7Action& action, Arm7Action* sent = nullptr);

  Pose3 GripperPose() const { return ik_.SitePose(data_.get()); }
  // Opening of the jaws in metres (0 closed).
  double GripperOpening() const;
  const mjModel* model() const { return model_.get(); }
  mjData* data() { return data_.get(); }

 private:
  Arm7Params params_;
  ModelPtr model_;
  DataPtr data_;
  IkController ik_;
  int substeps_;
  int left_, right_;           // finger actuators
  std::vector<int> arm_dofs_;  // gravity-compensated
};

}  // namespace anyact::sim::arm
