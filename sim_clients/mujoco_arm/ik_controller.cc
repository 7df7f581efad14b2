#include "sim_clients/mujoco_arm/ik_controller.h"

#include <algorithm>

#include <Eigen/Dense>

#include "core/error.h"

namespace anyact::sim::arm {

IkController::IkController(const mjModel* model, const std::string& site,
                           const std::vector<std::string>& joints, const IkParams& params)
    : model_(model), params_(params), scratch_(mj_makeData(model)) {
  site_ = mj_name2id(model, mjOBJ_SITE, site.c_str());
  if (site_ < 0) throw core::ConfigError("arm model", "site", site, "no such site");
  for (const std::string& name : joints) {
    const int j = mj_name2id(model, mjOBJ_JOINT, name.c_str());
    if (j < 0) throw core::ConfigError("arm model", "joint", name, "no such joint");
    qpos_index_.push_back(model->jnt_qposadr[j]);
    dof_index_.push_back(model->jnt_dofadr[j]);
    int actuator = -1;
    for (int a = 0; a < model->nu; ++a) {
      if (model->actuator_trnid[2 * a] == j) actuator = a;
    }
    if (actuator < 0) throw core::ConfigError("arm model", "joint", name, "has no actuator");
    actuator_index_.push_back(actuator);
  }
}

IkController::~IkController() { mj_deleteData(scratch_); }

Pose3 IkController::SitePose(const mjData* data) const {
  Pose3 p;
  for (int i = 0; i < 3; ++i) p.position[i] = data->site_xpos[3 * site_ + i];
  mju_mat2Quat(p.quat.data(), data->site_xmat + 9 * site_);
  return p;
}

std::vector<double> IkController::Joints(const mjData* data) const {
  std::vector<double> q(qpos_index_.size());
  for (size_t i = 0; i < q.size(); ++i) q[i] = data->qpos[qpos_index_[i]];
  return q;
}

double IkController::Clamp(int i, double q) const {
  const int j = model_->actuator_trnid[2 * actuator_index_[i]];
  if (!model_->jnt_limited[j]) return q;
  return std::clamp(q, model_->jnt_range[2 * j], model_->jnt_range[2 * j + 1]);
}

std::vector<double> IkController::SolveJoints(const mjData* data, const Pose3& target,
                                              int iterations) {
  const int n = num_joints();
  // Iterate on a copy of the positions; only the kinematics are needed.
  mju_copy(scratch_->qpos, data->qpos, model_->nq);
  Eigen::VectorXd q(n);
  for (int i = 0; i < n; ++i) q[i] = data->qpos[qpos_index_[i]];
  std::vector<mjtNum> jacp(3 * model_->nv), jacr(3 * model_->nv);
  for (int it = 0; it < iterations; ++it) {
    mj_kinematics(model_, scratch_);
    mj_comPos(model_, scratch_);
    const Pose3 now = SitePose(scratch_);
    Eigen::Matrix<double, 6, 1> err;
    for (int i = 0; i < 3; ++i) err[i] = target.position[i] - now.position[i];
    mjtNum inv[4], diff[4], vel[3];
    mju_negQuat(inv, now.quat.data());
    mju_mulQuat(diff, target.quat.data(), inv);
    mju_quat2Vel(vel, diff, 1.0);  // rotation vector, world frame
    for (int i = 0; i < 3; ++i) err[3 + i] = vel[i];
    mj_jacSite(model_, scratch_, jacp.data(), jacr.data(), site_);
    Eigen::MatrixXd J(6, n);
    for (int i = 0; i < n; ++i) {
      for (int r = 0; r < 3; ++r) {
        J(r, i) = jacp[r * model_->nv + dof_index_[i]];
        J(3 + r, i) = jacr[r * model_->nv + dof_index_[i]];
      }
    }
    const double l2 = params_.damping * params_.damping;
    const Eigen::Matrix<double, 6, 6> A =
        J * J.transpose() + l2 * Eigen::Matrix<double, 6, 6>::Identity();
    q += J.transpose() * A.ldlt().solve(err);
    for (int i = 0; i < n; ++i) scratch_->qpos[qpos_index_[i]] = q[i] = Clamp(i, q[i]);
  }
  return std::vector<double>(q.data(), q.data() + n);
}

void IkController::Solve(const mjData* data, const Pose3& target, mjData* ctrl_out) {
  const std::vector<double> q = SolveJoints(data, target, params_.iterations);
  // Bound the step so a far target is approached smoothly, and hand the targets to the servos.
  for (int i = 0; i < num_joints(); ++i) {
    const double q0 = data->qpos[qpos_index_[i]];
    const double step = std::clamp(q[i] - q0, -params_.max_joint_step, params_.max_joint_step);
    ctrl_out->ctrl[actuator_index_[i]] = Clamp(i, q0 + step);
  }
}

}  // namespace anyact::sim::arm
