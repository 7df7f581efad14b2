#pragma once
// End-effector control by damped least squares on MuJoCo's site Jacobian: a target pose of the
// gripper site becomes joint position targets for the arm's position servos. The arm's action
// spaces (LIBERO's delta pose, delta position + yaw, ...) all reduce to such a target.

#include <array>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

namespace anyact::sim::arm {

struct Pose3 {
  std::array<double, 3> position{};        // metres, world frame
  std::array<double, 4> quat{1, 0, 0, 0};  // w, x, y, z
};

struct IkParams {
  double damping = 0.05;        // lambda of (J J^T + lambda^2 I)
  double max_joint_step = 0.2;  // radians per solve, so a far target is approached smoothly
  int iterations = 3;           // Gauss-Newton steps per solve on a scratch copy of the state
};

class IkController {
 public:
  // `site` is the end effector; `joints` the arm joints in order (each a hinge with one actuator
  // of the same index in model->actuator).
  IkController(const mjModel* model, const std::string& site,
               const std::vector<std::string>& joints, const IkParams& params = {});
  ~IkController();
  IkController(const IkController&) = delete;
  IkController& operator=(const IkController&) = delete;

  Pose3 SitePose(const mjData* data) const;
  // Writes joint position targets that move the site towards `target` into data->ctrl.
  void Solve(const mjData* data, const Pose3& target, mjData* ctrl_out);
  // Joint positions (within limits) that put the site at `target`, from `iterations` unbounded
  // Gauss-Newton steps starting at the joints of `data`.
  std::vector<double> SolveJoints(const mjData* data, const Pose3& target, int iterations);
  // Current positions of the controlled joints.
  std::vector<double> Joints(const mjData* data) const;
  int num_joints() const { return static_cast<int>(qpos_index_.size()); }

 private:
  const mjModel* model_;
  int site_;
  std::vector<int> qpos_index_, dof_index_, actuator_index_;
  IkParams params_;
  double Clamp(int i, double q) const;  // to joint i's range
  mjData* scratch_;                     // for the iterations, so the real state is never touched
};

}  // namespace anyact::sim::arm
