#pragma once
// The MJCF of a whole scene: table, light, the embodiment's camera, its kinematic chain with the
// shared parallel-jaw gripper, and the suite's objects.

#include <string>

#include "sim_clients/mujoco_arm/arm_design.h"

namespace anyact::sim::arm {

// Names the scene gives the gripper, for controllers and predicates.
inline constexpr char kGripSite[] = "grip";  // between the fingertips
inline constexpr char kHandBody[] = "hand";
inline constexpr double kFingerOpen = 0.045;  // slide of each finger when fully open, metres
inline constexpr double kTableTop = 0.0;      // z of the table's surface
// The camera on the hand every arm carries (LIBERO's eye-in-hand): it looks past the fingers.
inline constexpr char kWristCamera[] = "wristview";
// The largest frame a scene renders (its offscreen buffer), LIBERO's 256 px.
inline constexpr int kMaxImageSize = 256;

// `objects` is MJCF inserted into the worldbody (see scene_objects.h).
std::string SceneXml(const ArmDesign& design, const std::string& objects = "");

// The joint names of the chain: j1..jN.
std::string ChainJointName(int i);

}  // namespace anyact::sim::arm
