#pragma once
// The arm embodiments, each described as data: a kinematic chain of MuJoCo primitives, its camera,
// control rate and action space. One parallel-jaw gripper serves all of them, so that the suites'
// objects are grasped the same way whatever carries the gripper.

#include <array>
#include <string>
#include <vector>

namespace anyact::sim::arm {

enum class ActionSpace {
  kDeltaPose,         // LIBERO: dpos(3) x position_scale, axis-angle(3) x rotation_scale, grip
  kDeltaPositionYaw,  // dpos(3) x position_scale, dyaw x rotation_scale, grip (pointing down)
  kJointDelta,        // one delta per arm joint x joint_scale, grip
};

struct ChainJoint {
  std::string type = "hinge";  // hinge or slide
  std::array<double, 3> axis{0, 0, 1};
  std::array<double, 3> body_pos{};  // of this joint's body in its parent's frame
  double lower = -2.9, upper = 2.9;
  double kp = 600;   // position servo gain
  std::string geom;  // MJCF of the link's geoms, in the body's frame ("" for none)
};

struct ArmDesign {
  std::string name;  // the embodiment name, e.g. "arm7"
  std::array<double, 3> base_pos{};
  std::string base_geom;
  std::vector<ChainJoint> joints;
  std::array<double, 4> hand_quat{1, 0, 0, 0};          // the gripper's frame on the last link
  std::vector<double> home_seed;                        // a joint guess near the home pose
  std::array<double, 3> home_position{-0.12, 0, 0.22};  // gripper site at home, pointing down
  double home_yaw = 0;
  std::string camera;      // name of the camera the embodiment sees through
  std::string camera_xml;  // its MJCF
  double control_rate_hz = 20;
  ActionSpace action_space = ActionSpace::kDeltaPose;
  double position_scale = 0.05;  // metres per unit action
  double rotation_scale = 0.5;   // radians per unit action
  double joint_scale = 0.1;      // radians per unit action (kJointDelta)
  bool pretraining = true;       // used in pretraining (false: held out for data efficiency)
  bool actions_recorded = true;  // false: its videos are used without their actions
};

int ActionDim(const ArmDesign& d);

// The embodiments: "arm7" (LIBERO's), "arm6", "arm5" (held out), "hand" (video only).
const std::vector<ArmDesign>& ArmDesigns();
// Throws core::ConfigError naming `key` and the known names when `name` is not one of them.
const ArmDesign& ArmDesignByName(const std::string& name, const std::string& key = "--embodiment");

}  // namespace anyact::sim::arm
