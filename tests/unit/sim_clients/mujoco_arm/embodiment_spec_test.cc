// Each arm embodiment's spec.yaml says what the simulator does: name, action space and size,
// control rate, camera and role agree with its design.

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
    EXPECT_EQ(spec["action_space"]["dim"].as<int>(), ActionDim(d)) << d.name;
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
  }
}

}  // namespace
}  // namespace anyact::sim::arm
