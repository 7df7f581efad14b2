#pragma once
// One arm embodiment in its scene, driven in its own action space. Every action space reduces to
// joint position targets for the servos: pose deltas through the damped-least-squares controller,
// joint deltas directly. Each action is held for one control period of physics.

#include <array>
#include <map>
#include <span>
#include <string>
#include <vector>

#include "core/status.h"
#include "sim_clients/mujoco_arm/arm_design.h"
#include "sim_clients/mujoco_arm/ik_controller.h"
#include "sim_clients/mujoco_arm/mujoco_model.h"

namespace anyact::sim::arm {

// The gripper pointing straight down with its fingers' closing axis at `yaw` (world frame).
Pose3 DownPose(const std::array<double, 3>& position, double yaw);
// The yaw of a pose's x axis in the world's xy plane.
double YawOf(const Pose3& pose);
// q and -q are one rotation: flips `q` (4 values) onto `previous`'s side, so that a series of
// quaternions stays continuous (a gripper pointing down sits where a fixed sign rule flips).
void KeepQuaternionSide(const std::vector<float>& previous, std::vector<float>* q);

class ArmRobot {
 public:
  // `objects` is MJCF for the scene's objects (see scene_objects.h).
  explicit ArmRobot(const ArmDesign& design, const std::string& objects = "");

  void Reset();  // home pose, gripper open, objects where the MJCF put them
  int action_dim() const { return ActionDim(design_); }
  // Applies one action for one control period. Values are clipped to [-1, 1]; a wrong size or a
  // non-finite value holds the pose and returns an error. `sent` gets the clipped action.
  core::Status Step(std::span<const double> action, std::vector<double>* sent = nullptr);
  // The action of this embodiment's space that moves the gripper towards DownPose(position, yaw)
  // by at most `max_step` metres, with the gripper command `grip` (-1 open, +1 closed).
  std::vector<double> ActionToward(const std::array<double, 3>& position, double yaw, double grip,
                                   double max_step);
  // The no-op: hold still with the gripper open (LIBERO's settle action).
  std::vector<double> NoOp() const;

  Pose3 GripperPose() const { return ik_.SitePose(data_.get()); }
  double GripperOpening() const;  // between the fingers, metres (0 closed)
  // LIBERO's 8-D robot state: gripper position, axis-angle, the two finger slides.
  std::vector<float> Proprio() const;
  // LIBERO's low-dimensional keys: ee_pos (3), ee_ori (the gripper's quaternion w, x, y, z),
  // gripper_states (the two finger slides) and joint_states (one per arm joint).
  std::map<std::string, std::vector<float>> LowDimState() const;
  const ArmDesign& design() const { return design_; }
  const mjModel* model() const { return model_.get(); }
  mjData* data() { return data_.get(); }
  const mjData* data() const { return data_.get(); }
  int substeps() const { return substeps_; }

 private:
  void Physics();  // one control period with gravity compensation on the chain
  // Moves the goal by a delta, kept within a leash of the measured pose so that a blocked arm
  // does not wind up a far goal.
  void MoveGoal(const Pose3& now, const std::array<double, 3>& dpos, const double* drot);

  ArmDesign design_;
  ModelPtr model_;
  DataPtr data_;
  IkController ik_;
  int substeps_;
  int left_, right_;  // finger actuators
  int finger_qpos_[2];
  std::vector<int> chain_dofs_;  // gravity-compensated
  std::vector<double> home_;
  // Deltas accumulate on the commanded goal, not on the measured pose: the servos' lag would
  // otherwise turn a zero action into a slow creep.
  Pose3 goal_;
  std::vector<double> joint_goal_;
};

}  // namespace anyact::sim::arm
