// The 7-DoF arm's model and its damped-least-squares end-effector controller: it reaches
// commanded poses in real physics, deterministically.

#include <cmath>
#include <cstring>

#include <gtest/gtest.h>

#include "core/error.h"
#include "sim_clients/mujoco_arm/arm_robot.h"
#include "sim_clients/mujoco_arm/ik_controller.h"
#include "sim_clients/mujoco_arm/mujoco_model.h"

namespace anyact::sim::arm {
namespace {

const std::vector<std::string> kJoints = {"j1", "j2", "j3", "j4", "j5", "j6", "j7"};
constexpr int kSubsteps = 25;  // 20 Hz control on a 2 ms physics step

// The 7-DoF arm at home, driven by the controller alone (no gravity compensation).
struct Arm {
  Arm() : robot(ArmDesignByName("arm7")), model(robot.model()), data(robot.data()) {}
  ArmRobot robot;
  const mjModel* model;
  mjData* data;
};

double AngleBetween(const std::array<double, 4>& a, const std::array<double, 4>& b) {
  const double dot = std::abs(a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]);
  return 2 * std::acos(std::min(1.0, dot));
}

// Runs the controller towards target for `seconds`; returns the final site pose.
Pose3 Drive(Arm& arm, IkController& ik, const Pose3& target, double seconds) {
  for (int step = 0; step < static_cast<int>(seconds * 20); ++step) {
    ik.Solve(arm.data, target, arm.data);
    for (int i = 0; i < kSubsteps; ++i) {
      // Gravity compensation, as ArmRobot does; the controller corrects only the pose error.
      for (int dof = 0; dof < 7; ++dof) arm.data->qfrc_applied[dof] = arm.data->qfrc_bias[dof];
      mj_step(arm.model, arm.data);
    }
  }
  mj_forward(arm.model, arm.data);
  return ik.SitePose(arm.data);
}

TEST(Arm7Test, LoadsWithoutWarningsAndHomesAboveTheTable) {
  const int warnings = MujocoWarningCount();
  Arm arm;
  EXPECT_EQ(arm.model->nu, 9);
  IkController ik(arm.model, "grip", kJoints);
  const Pose3 home = ik.SitePose(arm.data);
  EXPECT_GT(home.position[2], 0.1);
  EXPECT_LT(home.position[2], 0.5);
  // The gripper points down: the site's z axis is the world's -z.
  const int site = mj_name2id(arm.model, mjOBJ_SITE, "grip");
  EXPECT_LT(arm.data->site_xmat[9 * site + 8], -0.95);
  EXPECT_EQ(MujocoWarningCount(), warnings);
}

TEST(Arm7Test, BadMjcfIsAConfigErrorWithMujocosMessage) {
  try {
    LoadModelFromXml("<mujoco><worldbody><geom type='nosuch'/></worldbody></mujoco>", "broken");
    FAIL() << "a broken model loaded";
  } catch (const core::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("broken"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("nosuch"), std::string::npos) << e.what();
  }
}

TEST(IkControllerTest, ReachesCommandedPositionsWithinACentimetre) {
  const double offsets[][3] = {{0.08, 0, 0}, {-0.08, 0, 0}, {0, 0.1, 0},        {0, -0.1, 0},
                               {0, 0, -0.1}, {0, 0, 0.08},  {0.06, 0.06, -0.06}};
  for (const auto& o : offsets) {
    Arm arm;
    IkController ik(arm.model, "grip", kJoints);
    Pose3 target = ik.SitePose(arm.data);
    for (int i = 0; i < 3; ++i) target.position[i] += o[i];
    const Pose3 reached = Drive(arm, ik, target, 3.0);
    double err = 0;
    for (int i = 0; i < 3; ++i) err += std::pow(reached.position[i] - target.position[i], 2);
    EXPECT_LT(std::sqrt(err), 0.01) << "offset " << o[0] << " " << o[1] << " " << o[2];
    EXPECT_LT(AngleBetween(reached.quat, target.quat), 0.05);
  }
}

TEST(IkControllerTest, ReachesACommandedYaw) {
  Arm arm;
  IkController ik(arm.model, "grip", kJoints);
  Pose3 target = ik.SitePose(arm.data);
  const double yaw[4] = {std::cos(0.2), 0, 0, std::sin(0.2)};  // 0.4 rad about world z
  mjtNum rotated[4];
  mju_mulQuat(rotated, yaw, target.quat.data());
  std::copy(rotated, rotated + 4, target.quat.begin());
  const Pose3 reached = Drive(arm, ik, target, 3.0);
  EXPECT_LT(AngleBetween(reached.quat, target.quat), 0.05);
}

TEST(IkControllerTest, SameCommandsGiveTheSameFinalState) {
  auto run = [] {
    Arm arm;
    IkController ik(arm.model, "grip", kJoints);
    Pose3 target = ik.SitePose(arm.data);
    target.position[0] += 0.05;
    target.position[2] -= 0.05;
    Drive(arm, ik, target, 1.0);
    return std::vector<double>(arm.data->qpos, arm.data->qpos + arm.model->nq);
  };
  const auto a = run(), b = run();
  EXPECT_EQ(0, std::memcmp(a.data(), b.data(), a.size() * sizeof(double)));
}

}  // namespace
}  // namespace anyact::sim::arm
