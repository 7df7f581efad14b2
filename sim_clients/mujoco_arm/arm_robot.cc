#include "sim_clients/mujoco_arm/arm_robot.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/error.h"
#include "sim_clients/mujoco_arm/scene_xml.h"

namespace anyact::sim::arm {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::vector<std::string> ChainJoints(const ArmDesign& d) {
  std::vector<std::string> names;
  for (size_t i = 0; i < d.joints.size(); ++i) names.push_back(ChainJointName(static_cast<int>(i)));
  return names;
}

double WrapAngle(double a) { return std::remainder(a, 2 * kPi); }

}  // namespace

Pose3 DownPose(const std::array<double, 3>& position, double yaw) {
  // Rz(yaw) * Rx(pi): the z axis points down and the x axis at `yaw`.
  Pose3 p;
  p.position = position;
  p.quat = {0, std::cos(yaw / 2), std::sin(yaw / 2), 0};
  return p;
}

double YawOf(const Pose3& pose) {
  mjtNum mat[9];
  mju_quat2Mat(mat, pose.quat.data());
  return std::atan2(mat[3], mat[0]);
}

ArmRobot::ArmRobot(const ArmDesign& design, const std::string& objects)
    : design_(design),
      model_(LoadModelFromXml(SceneXml(design, objects), design.name)),
      data_(mj_makeData(model_.get())),
      ik_(model_.get(), kGripSite, ChainJoints(design)) {
  substeps_ = static_cast<int>(std::lround(1.0 / (design.control_rate_hz * model_->opt.timestep)));
  left_ = mj_name2id(model_.get(), mjOBJ_ACTUATOR, "grip_left");
  right_ = mj_name2id(model_.get(), mjOBJ_ACTUATOR, "grip_right");
  const char* fingers[2] = {"finger_left", "finger_right"};
  for (int f = 0; f < 2; ++f) {
    finger_qpos_[f] = model_->jnt_qposadr[mj_name2id(model_.get(), mjOBJ_JOINT, fingers[f])];
  }
  for (const std::string& j : ChainJoints(design)) {
    chain_dofs_.push_back(model_->jnt_dofadr[mj_name2id(model_.get(), mjOBJ_JOINT, j.c_str())]);
  }
  if (design.home_seed.size() != design.joints.size()) {
    throw core::ConfigError(design.name, "home_seed", std::to_string(design.home_seed.size()),
                            "needs one value per joint");
  }
  // The home pose: the seed refined until the gripper is at home_position, pointing down.
  mj_resetData(model_.get(), data_.get());
  for (size_t i = 0; i < design.joints.size(); ++i) {
    data_->qpos[model_->jnt_qposadr[i]] = design.home_seed[i];
  }
  mj_forward(model_.get(), data_.get());
  // Of the two equivalent yaws of the symmetric gripper, the one nearer the seed's.
  double yaw = design.home_yaw;
  if (std::abs(WrapAngle(yaw - YawOf(GripperPose()))) > kPi / 2) yaw += kPi;
  home_ = ik_.SolveJoints(data_.get(), DownPose(design.home_position, yaw), 200);
  Reset();
}

void ArmRobot::Reset() {
  mj_resetData(model_.get(), data_.get());
  for (size_t i = 0; i < home_.size(); ++i) {
    data_->qpos[model_->jnt_qposadr[i]] = home_[i];
    data_->ctrl[i] = home_[i];
  }
  data_->ctrl[left_] = data_->ctrl[right_] = kFingerOpen;
  for (int f : finger_qpos_) data_->qpos[f] = kFingerOpen;
  mj_forward(model_.get(), data_.get());
  goal_ = GripperPose();
  joint_goal_ = home_;
}

void ArmRobot::MoveGoal(const Pose3& now, const std::array<double, 3>& dpos, const double* drot) {
  constexpr double kLeash = 0.03;  // metres
  for (int i = 0; i < 3; ++i) {
    goal_.position[i] =
        std::clamp(goal_.position[i] + dpos[i], now.position[i] - kLeash, now.position[i] + kLeash);
  }
  mjtNum axis[3] = {drot[0], drot[1], drot[2]};
  const mjtNum angle = mju_normalize3(axis);
  if (angle > 0) {
    mjtNum delta[4], rotated[4];
    mju_axisAngle2Quat(delta, axis, angle);
    mju_mulQuat(rotated, delta, goal_.quat.data());
    std::copy(rotated, rotated + 4, goal_.quat.begin());
  }
}

std::vector<double> ArmRobot::NoOp() const {
  std::vector<double> a(action_dim(), 0.0);
  a.back() = -1;
  return a;
}

core::Status ArmRobot::Step(std::span<const double> action, std::vector<double>* sent) {
  const int n = action_dim();
  if (static_cast<int>(action.size()) != n) {
    return core::Status::Invalid(
        fmt::format("{} takes {} action values, got {}; holding", design_.name, n, action.size()));
  }
  std::vector<double> a(n);
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(action[i])) {
      return core::Status::Invalid(fmt::format("action[{}] is not finite; holding", i));
    }
    a[i] = std::clamp(action[i], -1.0, 1.0);
  }
  if (sent) *sent = a;
  const Pose3 now = GripperPose();
  const double s = design_.position_scale, r = design_.rotation_scale;
  switch (design_.action_space) {
    case ActionSpace::kDeltaPose: {
      const double drot[3] = {a[3] * r, a[4] * r, a[5] * r};
      MoveGoal(now, {a[0] * s, a[1] * s, a[2] * s}, drot);
      ik_.Solve(data_.get(), goal_, data_.get());
      break;
    }
    case ActionSpace::kDeltaPositionYaw: {
      const double drot[3] = {0, 0, 0};
      MoveGoal(now, {a[0] * s, a[1] * s, a[2] * s}, drot);
      goal_ = DownPose(goal_.position, YawOf(goal_) + a[3] * r);
      ik_.Solve(data_.get(), goal_, data_.get());
      break;
    }
    case ActionSpace::kJointDelta: {
      constexpr double kLeash = 0.3;  // radians
      for (int i = 0; i + 1 < n; ++i) {
        const double q = data_->qpos[model_->jnt_qposadr[i]];
        const double g =
            std::clamp(joint_goal_[i] + a[i] * design_.joint_scale, q - kLeash, q + kLeash);
        data_->ctrl[i] = joint_goal_[i] =
            std::clamp(g, design_.joints[i].lower, design_.joints[i].upper);
      }
      break;
    }
  }
  // Gripper: -1 fully open, +1 closed; each finger's servo gets the same target.
  data_->ctrl[left_] = data_->ctrl[right_] = kFingerOpen * (1.0 - a.back()) / 2.0;
  Physics();
  return {};
}

void ArmRobot::Physics() {
  for (int i = 0; i < substeps_; ++i) {
    // Gravity compensation on the chain, as real arm controllers do: without it the servos sag,
    // and targets set relative to the sagging pose would drift down step by step.
    for (int dof : chain_dofs_) data_->qfrc_applied[dof] = data_->qfrc_bias[dof];
    mj_step(model_.get(), data_.get());
  }
  mj_forward(model_.get(), data_.get());
}

std::vector<double> ArmRobot::ActionToward(const std::array<double, 3>& position, double yaw,
                                           double grip, double max_step) {
  // Relative to what the deltas move: the commanded goal, or for joint deltas the measured pose.
  const Pose3 now = design_.action_space == ActionSpace::kJointDelta ? GripperPose() : goal_;
  // The waypoint: at most max_step along the straight line to the target.
  std::array<double, 3> delta;
  double norm = 0;
  for (int i = 0; i < 3; ++i) norm += (delta[i] = position[i] - now.position[i]) * delta[i];
  norm = std::sqrt(norm);
  if (norm > max_step) {
    for (double& v : delta) v *= max_step / norm;
  }
  // Fingers are symmetric: of yaw and yaw + pi, turn to the nearer one.
  double dyaw = WrapAngle(yaw - YawOf(now));
  if (dyaw > kPi / 2) dyaw -= kPi;
  if (dyaw < -kPi / 2) dyaw += kPi;
  const double max_turn = 0.5 * design_.rotation_scale;
  dyaw = std::clamp(dyaw, -max_turn, max_turn);
  std::vector<double> a(action_dim(), 0.0);
  switch (design_.action_space) {
    case ActionSpace::kDeltaPose: {
      const Pose3 goal = DownPose(position, YawOf(now) + dyaw);
      mjtNum inv[4], diff[4], vel[3];
      mju_negQuat(inv, now.quat.data());
      mju_mulQuat(diff, goal.quat.data(), inv);
      mju_quat2Vel(vel, diff, 1.0);
      for (int i = 0; i < 3; ++i) {
        a[i] = delta[i] / design_.position_scale;
        a[3 + i] = vel[i] / design_.rotation_scale;
      }
      break;
    }
    case ActionSpace::kDeltaPositionYaw:
      for (int i = 0; i < 3; ++i) a[i] = delta[i] / design_.position_scale;
      a[3] = dyaw / design_.rotation_scale;
      break;
    case ActionSpace::kJointDelta: {
      std::array<double, 3> waypoint;
      for (int i = 0; i < 3; ++i) waypoint[i] = now.position[i] + delta[i];
      const std::vector<double> q =
          ik_.SolveJoints(data_.get(), DownPose(waypoint, YawOf(now) + dyaw), 10);
      for (size_t i = 0; i < q.size(); ++i) a[i] = (q[i] - joint_goal_[i]) / design_.joint_scale;
      break;
    }
  }
  for (double& v : a) v = std::clamp(v, -1.0, 1.0);
  a.back() = grip;
  return a;
}

double ArmRobot::GripperOpening() const {
  return data_->qpos[finger_qpos_[0]] + data_->qpos[finger_qpos_[1]];
}

std::vector<float> ArmRobot::Proprio() const {
  const Pose3 p = GripperPose();
  mjtNum vel[3];
  mju_quat2Vel(vel, p.quat.data(), 1.0);
  return {static_cast<float>(p.position[0]),
          static_cast<float>(p.position[1]),
          static_cast<float>(p.position[2]),
          static_cast<float>(vel[0]),
          static_cast<float>(vel[1]),
          static_cast<float>(vel[2]),
          static_cast<float>(data_->qpos[finger_qpos_[0]]),
          static_cast<float>(data_->qpos[finger_qpos_[1]])};
}

std::map<std::string, std::vector<float>> ArmRobot::LowDimState() const {
  const Pose3 p = GripperPose();
  std::map<std::string, std::vector<float>> state;
  state["ee_pos"] = {static_cast<float>(p.position[0]), static_cast<float>(p.position[1]),
                     static_cast<float>(p.position[2])};
  state["ee_ori"] = {static_cast<float>(p.quat[0]), static_cast<float>(p.quat[1]),
                     static_cast<float>(p.quat[2]), static_cast<float>(p.quat[3])};
  state["gripper_states"] = {static_cast<float>(data_->qpos[finger_qpos_[0]]),
                             static_cast<float>(data_->qpos[finger_qpos_[1]])};
  std::vector<float>& joints = state["joint_states"];
  for (size_t i = 0; i < design_.joints.size(); ++i)
    joints.push_back(static_cast<float>(data_->qpos[model_->jnt_qposadr[i]]));
  return state;
}

void KeepQuaternionSide(const std::vector<float>& previous, std::vector<float>* q) {
  if (previous.size() != 4 || q->size() != 4) return;
  float dot = 0;
  for (int i = 0; i < 4; ++i) dot += previous[i] * (*q)[i];
  if (dot < 0)
    for (float& v : *q) v = -v;
}

}  // namespace anyact::sim::arm
