#include "sim_clients/mujoco_arm/arm7_robot.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "sim_clients/mujoco_arm/arm7.h"

namespace anyact::sim::arm {

Arm7Robot::Arm7Robot(const std::string& objects, const Arm7Params& params)
    : params_(params),
      model_(LoadModelFromXml(Arm7Xml(objects), "arm7")),
      data_(mj_makeData(model_.get())),
      ik_(model_.get(), "grip", {"j1", "j2", "j3", "j4", "j5", "j6", "j7"}) {
  substeps_ = static_cast<int>(std::lround(1.0 / (params_.control_rate_hz * model_->opt.timestep)));
  left_ = mj_name2id(model_.get(), mjOBJ_ACTUATOR, "grip_left");
  right_ = mj_name2id(model_.get(), mjOBJ_ACTUATOR, "grip_right");
  for (const char* j : {"j1", "j2", "j3", "j4", "j5", "j6", "j7"}) {
    arm_dofs_.push_back(model_->jnt_dofadr[mj_name2id(model_.get(), mjOBJ_JOINT, j)]);
  }
  Reset();
}

void Arm7Robot::Reset() {
  mj_resetData(model_.get(), data_.get());
  for (int i = 0; i < 7; ++i) {
    data_->qpos[model_->jnt_qposadr[i]] = kArm7Home[i];
    data_->ctrl[i] = kArm7Home[i];
  }
  data_->ctrl[left_] = data_->ctrl[right_] = params_.finger_open;
  for (const char* finger : {"finger_left", "finger_right"}) {
    const int j = mj_name2id(model_.get(), mjOBJ_JOINT, finger);
    data_->qpos[model_->jnt_qposadr[j]] = params_.finger_open;
  }
  mj_forward(model_.get(), data_.get());
}

core::Status Arm7Robot::Step(const Arm7Action& action, Arm7Action* sent) {
  Arm7Action a;
  for (int i = 0; i < kArm7ActionDim; ++i) {
    if (!std::isfinite(action[i])) {
      return core::Status::Invalid(fmt::format("action[{}] is not finite; holding", i));
    }
    a[i] = std::clamp(action[i], -1.0, 1.0);
  }
  if (sent) *sent = a;
  // The target: the current pose moved by the scaled deltas (position, then world-frame rotation).
  const Pose3 now = GripperPose();
  Pose3 target = now;
  for (int i = 0; i < 3; ++i) target.position[i] += a[i] * params_.position_scale;
  mjtNum axis[3] = {a[3], a[4], a[5]};
  const mjtNum angle = mju_normalize3(axis) * params_.rotation_scale;
  if (angle > 0) {
    mjtNum delta[4], rotated[4];
    mju_axisAngle2Quat(delta, axis, angle);
    mju_mulQuat(rotated, delta, now.quat.data());
    std::copy(rotated, rotated + 4, target.quat.begin());
  }
  ik_.Solve(data_.get(), target, data_.get());
  // Gripper: -1 fully open, +1 closed; each finger's servo gets the same target.
  const double open = params_.finger_open * (1.0 - a[6]) / 2.0;
  data_->ctrl[left_] = data_->ctrl[right_] = open;
  for (int i = 0; i < substeps_; ++i) {
    // Gravity compensation on the arm's joints, as real arm controllers do: without it the
    // servos sag, and targets set relative to the sagging pose would drift down step by step.
    for (int dof : arm_dofs_) data_->qfrc_applied[dof] = data_->qfrc_bias[dof];
    mj_step(model_.get(), data_.get());
  }
  mj_forward(model_.get(), data_.get());
  return {};
}

double Arm7Robot::GripperOpening() const {
  const int l = mj_name2id(model_.get(), mjOBJ_JOINT, "finger_left");
  const int r = mj_name2id(model_.get(), mjOBJ_JOINT, "finger_right");
  return data_->qpos[model_->jnt_qposadr[l]] + data_->qpos[model_->jnt_qposadr[r]];
}

}  // namespace anyact::sim::arm
