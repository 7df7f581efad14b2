// LIBERO's action convention on the 7-DoF arm: deltas move the gripper by their scaled amounts,
// the gripper opens and closes, bad actions are clipped or refused without moving anything.

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "sim_clients/mujoco_arm/arm7_robot.h"

namespace anyact::sim::arm {
namespace {

TEST(Arm7RobotTest, PositionDeltasMoveTheGripperByTheirScaledAmount) {
  Arm7Robot robot;
  const Pose3 start = robot.GripperPose();
  for (int i = 0; i < 10; ++i) ASSERT_TRUE(robot.Step({0.2, 0, 0, 0, 0, 0, -1}).ok());
  const Pose3 end = robot.GripperPose();
  // 10 steps x 0.2 x 0.05 m = 0.1 m along x; the servos lag a little behind the last target.
  EXPECT_NEAR(end.position[0] - start.position[0], 0.1, 0.02);
  EXPECT_NEAR(end.position[1], start.position[1], 0.01);
  EXPECT_NEAR(end.position[2], start.position[2], 0.01);
  for (int i = 0; i < 4; ++i) ASSERT_TRUE(robot.Step({0, 0, -0.5, 0, 0, 0, -1}).ok());
  EXPECT_NEAR(robot.GripperPose().position[2] - end.position[2], -0.1, 0.03);
}

TEST(Arm7RobotTest, GripperClosesAndOpens) {
  Arm7Robot robot;
  EXPECT_GT(robot.GripperOpening(), 0.07);
  for (int i = 0; i < 10; ++i) ASSERT_TRUE(robot.Step({0, 0, 0, 0, 0, 0, 1}).ok());
  EXPECT_LT(robot.GripperOpening(), 0.005);
  for (int i = 0; i < 10; ++i) ASSERT_TRUE(robot.Step({0, 0, 0, 0, 0, 0, -1}).ok());
  EXPECT_GT(robot.GripperOpening(), 0.07);
}

TEST(Arm7RobotTest, OutOfRangeIsClippedAndNonFiniteIsRefused) {
  Arm7Robot robot;
  Arm7Action sent{};
  ASSERT_TRUE(robot.Step({3.0, -2.0, 0, 0, 0, 0, 0}, &sent).ok());
  EXPECT_EQ(sent[0], 1.0);
  EXPECT_EQ(sent[1], -1.0);
  const std::vector<double> before(robot.data()->qpos, robot.data()->qpos + robot.model()->nq);
  const core::Status s = robot.Step({0, std::nan(""), 0, 0, 0, 0, 0});
  EXPECT_FALSE(s.ok());
  EXPECT_EQ(s.message(), "action[1] is not finite; holding");
  const std::vector<double> after(robot.data()->qpos, robot.data()->qpos + robot.model()->nq);
  EXPECT_EQ(before, after);
}

}  // namespace
}  // namespace anyact::sim::arm
