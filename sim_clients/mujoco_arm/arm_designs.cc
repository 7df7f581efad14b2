#include <fmt/format.h>
#include <mujoco/mujoco.h>

#include "core/error.h"
#include "sim_clients/mujoco_arm/arm_design.h"

namespace anyact::sim::arm {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A capsule link of `length` along the body's z.
std::string Link(double length, double radius, const char* rgba = "0.85 0.85 0.88 1") {
  return fmt::format(R"(<geom type="capsule" size="{}" fromto="0 0 0 0 0 {}" rgba="{}"/>)", radius,
                     length, rgba);
}
std::string Ball(double radius) {
  return fmt::format(R"(<geom type="sphere" size="{}" rgba="0.3 0.3 0.35 1"/>)", radius);
}
// A camera at `pos` looking at `target` with the world's z up in the image.
std::string LookAtCamera(const char* name, std::array<double, 3> pos, std::array<double, 3> target,
                         double fovy) {
  double f[3] = {target[0] - pos[0], target[1] - pos[1], target[2] - pos[2]};
  const double up[3] = {0, 0, 1};
  double x[3], y[3];
  mju_normalize3(f);
  mju_cross(x, f, up);
  mju_normalize3(x);
  mju_cross(y, x, f);
  return fmt::format(
      R"(<camera name="{}" pos="{} {} {}" xyaxes="{:.4f} {:.4f} {:.4f} {:.4f} {:.4f} {:.4f}" fovy="{}"/>)",
      name, pos[0], pos[1], pos[2], x[0], x[1], x[2], y[0], y[1], y[2], fovy);
}

ChainJoint Hinge(char axis, std::array<double, 3> pos, double lo, double hi, std::string geom) {
  ChainJoint j;
  j.axis = {axis == 'x' ? 1.0 : 0.0, axis == 'y' ? 1.0 : 0.0, axis == 'z' ? 1.0 : 0.0};
  j.body_pos = pos;
  j.lower = lo;
  j.upper = hi;
  j.geom = std::move(geom);
  return j;
}

// Panda-like: seven joints alternating roll and pitch, LIBERO's actions at 20 Hz, a front camera.
ArmDesign Arm7() {
  ArmDesign d;
  d.name = "arm7";
  d.base_pos = {-0.50, 0, 0};
  d.base_geom = R"(<geom type="cylinder" size="0.07 0.05" pos="0 0 0.05" rgba="0.3 0.3 0.3 1"/>)";
  d.joints = {Hinge('z', {0, 0, 0.1}, -2.9, 2.9, Link(0.23, 0.04)),
              Hinge('y', {0, 0, 0.23}, -1.76, 1.76, Link(0.38, 0.04)),
              Hinge('z', {0, 0, 0.38}, -2.9, 2.9, Ball(0.045)),
              Hinge('y', {0, 0, 0}, 0, 2.9, Link(0.36, 0.035)),
              Hinge('z', {0, 0, 0.36}, -2.9, 2.9, Ball(0.04)),
              Hinge('y', {0, 0, 0}, -1.6, 2.4, Link(0.08, 0.03)),
              Hinge('z', {0, 0, 0.08}, -2.9, 2.9, "")};
  d.home_seed = {0.0, 0.35, 0.0, 1.85, 0.0, 0.94, 0.0};
  d.camera = "agentview";
  // In front of the table facing the robot, as LIBERO's agentview.
  d.camera_xml = LookAtCamera("agentview", {0.5, 0.0, 0.8}, {-0.12, 0, 0.0}, 55);
  d.control_rate_hz = 20;
  d.action_space = ActionSpace::kDeltaPose;
  return d;
}

// Smaller, UR-like: yaw, two pitches, roll, pitch, roll; delta position + yaw at 10 Hz, seen from
// the front left.
ArmDesign Arm6() {
  ArmDesign d;
  d.name = "arm6";
  d.base_pos = {-0.40, 0, 0};
  d.base_geom = R"(<geom type="box" size="0.06 0.06 0.03" pos="0 0 0.03" rgba="0.15 0.2 0.35 1"/>)";
  const char* blue = "0.35 0.45 0.75 1";
  d.joints = {Hinge('z', {0, 0, 0.06}, -2.9, 2.9, Link(0.18, 0.035, blue)),
              Hinge('y', {0, 0, 0.18}, -1.9, 1.9, Link(0.30, 0.033, blue)),
              Hinge('y', {0, 0, 0.30}, 0, 2.9, Link(0.30, 0.03, blue)),
              Hinge('z', {0, 0, 0.30}, -2.9, 2.9, Ball(0.035)),
              Hinge('y', {0, 0, 0}, -2.0, 2.0, Link(0.06, 0.028, blue)),
              Hinge('z', {0, 0, 0.06}, -2.9, 2.9, "")};
  d.home_seed = {0.0, 0.2, 1.9, 0.0, 1.0, 0.0};
  d.camera = "leftview";
  d.camera_xml = LookAtCamera("leftview", {-0.5, 0.8, 1.05}, {0.0, -0.02, 0.05}, 42);
  d.control_rate_hz = 10;
  d.action_space = ActionSpace::kDeltaPositionYaw;
  d.position_scale = 0.06;
  d.rotation_scale = 0.4;
  return d;
}

// WidowX-like five joints (yaw, three pitches, roll) driven by joint deltas at 12.5 Hz, seen from
// the front right. Held out of pretraining.
ArmDesign Arm5() {
  ArmDesign d;
  d.name = "arm5";
  d.base_pos = {-0.45, 0, 0};
  d.base_geom = R"(<geom type="cylinder" size="0.06 0.03" pos="0 0 0.03" rgba="0.1 0.1 0.1 1"/>)";
  const char* dark = "0.25 0.25 0.25 1";
  d.joints = {Hinge('z', {0, 0, 0.06}, -2.9, 2.9, Link(0.20, 0.035, dark)),
              Hinge('y', {0, 0, 0.20}, -1.9, 1.9, Link(0.32, 0.03, dark)),
              Hinge('y', {0, 0, 0.32}, 0, 2.9, Link(0.30, 0.028, dark)),
              Hinge('y', {0, 0, 0.30}, -2.0, 2.0, Link(0.06, 0.026, dark)),
              Hinge('z', {0, 0, 0.06}, -2.9, 2.9, "")};
  d.home_seed = {0.0, 0.2, 1.9, 1.0, 0.0};
  d.camera = "rightview";
  d.camera_xml = LookAtCamera("rightview", {0.45, -0.65, 0.85}, {-0.05, 0, 0.05}, 60);
  d.control_rate_hz = 12.5;
  d.action_space = ActionSpace::kJointDelta;
  d.joint_scale = 0.1;
  d.pretraining = false;
  return d;
}

// A free-floating gripper (three slides and a yaw hinge): the same tasks from a camera of its
// own, recorded as videos whose actions are not used (the stand-in for human videos).
ArmDesign Hand() {
  ArmDesign d;
  d.name = "hand";
  d.base_pos = {0, 0, 0.5};
  ChainJoint x, y, z;
  x.type = y.type = z.type = "slide";
  x.axis = {1, 0, 0};
  y.axis = {0, 1, 0};
  z.axis = {0, 0, 1};
  x.lower = -0.6, x.upper = 0.6;
  y.lower = -0.6, y.upper = 0.6;
  z.lower = -0.5, z.upper = 0.3;
  x.kp = y.kp = z.kp = 3000;
  d.joints = {x, y, z, Hinge('z', {0, 0, 0}, -2 * kPi, 2 * kPi, "")};
  d.joints[3].kp = 300;
  d.hand_quat = {0, 1, 0, 0};  // fingers pointing down
  d.home_seed = {-0.12, 0, -0.2, 0};
  d.camera = "handview";
  d.camera_xml = LookAtCamera("handview", {-0.6, -0.55, 0.65}, {0, 0, 0.05}, 60);
  d.control_rate_hz = 20;
  d.action_space = ActionSpace::kDeltaPositionYaw;
  d.position_scale = 0.05;
  d.rotation_scale = 0.5;
  d.pretraining = true;
  d.actions_recorded = false;
  return d;
}

}  // namespace

int ActionDim(const ArmDesign& d) {
  switch (d.action_space) {
    case ActionSpace::kDeltaPose:
      return 7;
    case ActionSpace::kDeltaPositionYaw:
      return 5;
    case ActionSpace::kJointDelta:
      return static_cast<int>(d.joints.size()) + 1;
  }
  return 0;
}

const std::vector<ArmDesign>& ArmDesigns() {
  static const std::vector<ArmDesign> designs = {Arm7(), Arm6(), Arm5(), Hand()};
  return designs;
}

const ArmDesign& ArmDesignByName(const std::string& name, const std::string& key) {
  std::string known;
  for (const ArmDesign& d : ArmDesigns()) {
    if (d.name == name) return d;
    known += (known.empty() ? "" : ", ") + d.name;
  }
  throw core::ConfigError("arm embodiments", key, name, "not an embodiment; known: " + known);
}

}  // namespace anyact::sim::arm
