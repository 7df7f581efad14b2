#pragma once
// The 7-DoF arm with a parallel-jaw gripper (LIBERO's embodiment in spirit: a Panda-like chain of
// capsules), on a table, with a front "agentview" camera. MJCF text built from MuJoCo primitives.

#include <string>

namespace anyact::sim::arm {

// The arm's MJCF; `objects` is inserted into the worldbody (the suites' scene objects).
std::string Arm7Xml(const std::string& objects = "");

// Joint angles of the home pose: the gripper above the table, pointing down.
inline constexpr double kArm7Home[7] = {0.0, 0.35, 0.0, 1.85, 0.0, 0.94, 0.0};

}  // namespace anyact::sim::arm
