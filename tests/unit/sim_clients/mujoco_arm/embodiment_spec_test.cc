// Each arm embodiment's spec.yaml says what the simulator does: name, action space, its size and
// scales, control rate, camera and role agree with its design. Read as plain YAML because this
// target does not link the spec loader; tests/unit/embodiments checks the same through it.

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "sim_clients/mujoco_arm/arm_design.h"

namespace anyact::sim::arm {
namespace {

TEST(EmbodimentSpecTest, EverySpecMatchesItsDesign) {
  for (const ArmDesign& d : ArmDesigns()) {
    const YAML::Node spec =
        YAML::LoadFile(std::string(ANYACT_SOURCE_DIR) + "/embodiments/" + d.name + "/spec.yaml");
    EXPECT_EQ(spec["name"].as<std::string>(), d.name);
    EXPECT_EQ(spec["joints"].as<int>(), static_cast<int>(d.joints.size())) << d.name;
    EXPECT_DOUBLE_EQ(spec["control_rate_hz"].as<double>(), d.control_rate_hz) << d.name;
    EXPECT_EQ(spec["camera"]["name"].as<std::string>(), d.camera) << d.name;
    EXPECT_EQ(spec["pretraining"].as<bool>(), d.pretraining) << d.name;
    EXPECT_EQ(spec["actions_recorded"].as<bool>(), d.actions_recorded) << d.name;
    const std::string type = spec["action_space"]["type"].as<std::string>();
    const std::string expected = d.action_space == ActionSpace::kDeltaPose ? "delta_pose"
                                 : d.action_space == ActionSpace::kDeltaPositionYaw
                                     ? "delta_position_yaw"
                                     : "joint_delta";
    EXPECT_EQ(type, expected) << d.name;
    // One entry per action dimension; all but the gripper (the last) move by their scale.
    const YAML::Node dims = spec["action_space"]["dimensions"];
    ASSERT_EQ(static_cast<int>(dims.size()), ActionDim(d)) << d.name;
    EXPECT_EQ(dims[dims.size() - 1]["name"].as<std::string>(), "gripper") << d.name;
    for (std::size_t i = 0; i + 1 < dims.size(); ++i) {
      const double scale = d.action_space == ActionSpace::kJointDelta ? d.joint_scale
                           : i < 3                                    ? d.position_scale
                                                                      : d.rotation_scale;
      EXPECT_DOUBLE_EQ(dims[i]["scale"].as<double>(), scale) << d.name << " dimension " << i;
    }
  }
}

}  // namespace
}  // namespace anyact::sim::arm
