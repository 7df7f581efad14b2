// Every arm embodiment in its own action space: it homes pointing down, its actions move the
// gripper as scaled, the expert's ActionToward reaches commanded poses, the gripper closes and
// opens, bad actions are clipped or refused, and the same actions give the same final state.

#include <cmath>
#include <cstring>
#include <vector>

#include <gtest/gtest.h>

#include "sim_clients/mujoco_arm/arm_robot.h"

namespace anyact::sim::arm {
namespace {

double Distance(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return std::sqrt(std::pow(a[0] - b[0], 2) + std::pow(a[1] - b[1], 2) + std::pow(a[2] - b[2], 2));
}

// Tilt of the gripper away from straight down, radians.
double Tilt(const Pose3& p) {
  mjtNum mat[9];
  mju_quat2Mat(mat, p.quat.data());
  return std::acos(std::clamp(-mat[8], -1.0, 1.0));
}

class ArmRobotTest : public ::testing::TestWithParam<std::string> {
 protected:
  const ArmDesign& design() const { return ArmDesignByName(GetParam()); }
};

TEST_P(ArmRobotTest, HomesAtItsHomePosePointingDown) {
  const int warnings = MujocoWarningCount();
  ArmRobot robot(design());
  const Pose3 home = robot.GripperPose();
  EXPECT_LT(Distance(home.position, design().home_position), 0.005);
  EXPECT_LT(Tilt(home), 0.02);
  EXPECT_GT(robot.GripperOpening(), 0.085);
  // The home pose holds: 20 no-op steps move the gripper by less than 5 mm.
  for (int i = 0; i < 20; ++i) ASSERT_TRUE(robot.Step(robot.NoOp()).ok());
  EXPECT_LT(Distance(robot.GripperPose().position, home.position), 0.005);
  EXPECT_EQ(MujocoWarningCount(), warnings);
}

TEST_P(ArmRobotTest, ActionTowardReachesTargetsAroundTheWorkspace) {
  const std::array<double, 3> targets[] = {
      {0.1, 0.15, 0.05}, {-0.2, -0.2, 0.08}, {0.1, -0.2, 0.2}, {-0.1, 0.2, 0.03}, {0.0, 0.0, 0.3}};
  const double yaws[] = {0.0, 0.7, -1.2, 1.5, 0.3};
  for (int t = 0; t < 5; ++t) {
    ArmRobot robot(design());
    const int steps = static_cast<int>(4 * design().control_rate_hz);  // 4 s
    for (int i = 0; i < steps; ++i) {
      ASSERT_TRUE(robot.Step(robot.ActionToward(targets[t], yaws[t], -1, 0.02)).ok());
    }
    const Pose3 p = robot.GripperPose();
    EXPECT_LT(Distance(p.position, targets[t]), 0.01) << "target " << t;
    EXPECT_LT(Tilt(p), 0.05) << "target " << t;
    const double yaw_err = std::remainder(YawOf(p) - yaws[t], 3.14159265358979323846);
    EXPECT_LT(std::abs(yaw_err), 0.05) << "target " << t;
  }
}

TEST_P(ArmRobotTest, GripperClosesAndOpens) {
  ArmRobot robot(design());
  std::vector<double> close = robot.NoOp();
  close.back() = 1;
  for (int i = 0; i < 10; ++i) ASSERT_TRUE(robot.Step(close).ok());
  EXPECT_LT(robot.GripperOpening(), 0.005);
  for (int i = 0; i < 10; ++i) ASSERT_TRUE(robot.Step(robot.NoOp()).ok());
  EXPECT_GT(robot.GripperOpening(), 0.085);
}

TEST_P(ArmRobotTest, OutOfRangeIsClippedAndBadActionsAreRefused) {
  ArmRobot robot(design());
  std::vector<double> a = robot.NoOp(), sent;
  a[0] = 3.0;
  a[1] = -2.0;
  ASSERT_TRUE(robot.Step(a, &sent).ok());
  EXPECT_EQ(sent[0], 1.0);
  EXPECT_EQ(sent[1], -1.0);
  const std::vector<double> before(robot.data()->qpos, robot.data()->qpos + robot.model()->nq);
  a[1] = std::nan("");
  const core::Status s = robot.Step(a);
  EXPECT_FALSE(s.ok());
  EXPECT_EQ(s.message(), "action[1] is not finite; holding");
  a.push_back(0);
  EXPECT_FALSE(robot.Step(a).ok());
  const std::vector<double> after(robot.data()->qpos, robot.data()->qpos + robot.model()->nq);
  EXPECT_EQ(before, after);
}

TEST_P(ArmRobotTest, SameActionsGiveTheSameFinalState) {
  auto run = [this] {
    ArmRobot robot(design());
    for (int i = 0; i < 30; ++i) {
      std::vector<double> a = robot.NoOp();
      for (size_t k = 0; k + 1 < a.size(); ++k) a[k] = std::sin(0.3 * i + k);
      EXPECT_TRUE(robot.Step(a).ok());
    }
    return std::vector<double>(robot.data()->qpos, robot.data()->qpos + robot.model()->nq);
  };
  const auto a = run(), b = run();
  EXPECT_EQ(0, std::memcmp(a.data(), b.data(), a.size() * sizeof(double)));
}

INSTANTIATE_TEST_SUITE_P(Embodiments, ArmRobotTest,
                         ::testing::Values("arm7", "arm6", "arm5", "hand"));

TEST(ArmDesignTest, UnknownEmbodimentNamesTheKeyAndTheKnownOnes) {
  try {
    ArmDesignByName("arm9");
    FAIL();
  } catch (const std::exception& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("--embodiment"), std::string::npos) << what;
    EXPECT_NE(what.find("arm9"), std::string::npos) << what;
    EXPECT_NE(what.find("arm7, arm6, arm5, hand"), std::string::npos) << what;
  }
}

TEST(ArmDesignTest, EachEmbodimentHasItsOwnActionSpaceAndRate) {
  EXPECT_EQ(ActionDim(ArmDesignByName("arm7")), 7);
  EXPECT_EQ(ActionDim(ArmDesignByName("arm6")), 5);
  EXPECT_EQ(ActionDim(ArmDesignByName("arm5")), 6);
  EXPECT_EQ(ArmDesignByName("arm7").control_rate_hz, 20);
  EXPECT_EQ(ArmDesignByName("arm6").control_rate_hz, 10);
  EXPECT_FALSE(ArmDesignByName("arm5").pretraining);
  EXPECT_FALSE(ArmDesignByName("hand").actions_recorded);
}

// A gripper pointing down has w = 0 (a half turn about a horizontal axis): a fixed sign rule
// would flip its quaternion between steps; the series keeps to the previous step's side.
TEST(KeepQuaternionSideTest, FlipsOntoThePreviousSideOnly) {
  const std::vector<float> previous = {0.01f, 0.8f, 0.6f, 0.f};
  std::vector<float> opposite = {0.01f, -0.8f, -0.6f, 0.f};
  KeepQuaternionSide(previous, &opposite);
  EXPECT_EQ(opposite, (std::vector<float>{-0.01f, 0.8f, 0.6f, 0.f}));
  std::vector<float> same = {-0.02f, 0.79f, 0.61f, 0.f};
  KeepQuaternionSide(previous, &same);
  EXPECT_EQ(same, (std::vector<float>{-0.02f, 0.79f, 0.61f, 0.f}));
  std::vector<float> first = {0.f, -1.f, 0.f, 0.f};
  KeepQuaternionSide({}, &first);  // the first step of an episode has nothing to follow
  EXPECT_EQ(first, (std::vector<float>{0.f, -1.f, 0.f, 0.f}));
}

TEST_P(ArmRobotTest, LowDimStateHasLiberosKeysAndAUnitQuaternion) {
  ArmRobot robot(ArmDesignByName(GetParam()));
  const auto state = robot.LowDimState();
  EXPECT_EQ(state.at("ee_pos").size(), 3u);
  EXPECT_EQ(state.at("gripper_states").size(), 2u);
  EXPECT_EQ(state.at("joint_states").size(), ArmDesignByName(GetParam()).joints.size());
  const std::vector<float>& q = state.at("ee_ori");
  ASSERT_EQ(q.size(), 4u);
  EXPECT_NEAR(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3], 1.0, 1e-5);
  EXPECT_NEAR(q[0], 0.0, 0.05) << "home points down: a half turn about a horizontal axis";
}

}  // namespace
}  // namespace anyact::sim::arm
