// Offscreen rendering on the CPU (OSMesa): the agentview camera sees the table and a red cube.

#include <memory>

#include <gtest/gtest.h>

#include "sim_clients/mujoco_arm/arm_robot.h"
#include "sim_clients/mujoco_arm/mujoco_model.h"
#include "sim_clients/mujoco_arm/offscreen_renderer.h"

namespace anyact::sim::arm {
namespace {

TEST(OffscreenRendererTest, AgentviewSeesTheTableAndARedCube) {
  ArmRobot robot(ArmDesignByName("arm7"),
                 "<body pos='0.05 0.1 0.03'><freejoint/>"
                 "<geom type='box' size='0.03 0.03 0.03' rgba='0.9 0.1 0.1 1'/></body>");
  const mjModel* m = robot.model();
  mjData* d = robot.data();
  OffscreenRenderer renderer(m, {128, 128, false});
  std::vector<uint8_t> rgb;
  renderer.Render(m, d, "agentview", &rgb);
  ASSERT_EQ(rgb.size(), 128u * 128 * 3);
  int red = 0, table = 0;
  for (size_t i = 0; i < rgb.size(); i += 3) {
    red += rgb[i] > 120 && rgb[i + 1] < 60 && rgb[i + 2] < 60;
    table += rgb[i] > rgb[i + 2] + 30 && rgb[i + 1] > 60;  // the brown table top
  }
  EXPECT_GT(red, 10) << "the cube is not in view";
  EXPECT_GT(table, 128 * 128 / 4) << "the table does not fill the lower view";
  // The bottom rows are table, the top-left corner is the dark background behind it.
  EXPECT_GT(rgb[(127 * 128 + 64) * 3], rgb[0]);
  EXPECT_THROW(renderer.Render(m, d, "nosuch", &rgb), std::exception);
}

// A renderer made while another exists, which is then destroyed, still draws (the datagen
// worker's order when the task changes; 93% of a dataset's frames were black before the fix).
TEST(OffscreenRendererTest, ARendererOutlivingAnEarlierOneStillDraws) {
  ArmRobot first_robot(ArmDesignByName("arm7"), "");
  ArmRobot second_robot(ArmDesignByName("arm6"), "");
  auto first =
      std::make_unique<OffscreenRenderer>(first_robot.model(), RenderParams{64, 64, false});
  std::vector<uint8_t> rgb;
  first->Render(first_robot.model(), first_robot.data(), "agentview", &rgb);
  OffscreenRenderer second(second_robot.model(), {64, 64, false});
  first.reset();
  second.Render(second_robot.model(), second_robot.data(), "leftview", &rgb);
  int64_t sum = 0;
  for (uint8_t v : rgb) sum += v;
  EXPECT_GT(sum / static_cast<int64_t>(rgb.size()), 20) << "the frame is black";
}

}  // namespace
}  // namespace anyact::sim::arm
