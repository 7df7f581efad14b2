// Offscreen rendering on the CPU (OSMesa): the agentview camera sees the table and a red cube,
// a displaced or wandering camera moves the view, and drawn-only distractors appear where they are.

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "core/error.h"

#include "sim_clients/mujoco_arm/arm_robot.h"
#include "sim_clients/mujoco_arm/arm_scene.h"
#include "sim_clients/mujoco_arm/mujoco_model.h"
#include "sim_clients/mujoco_arm/offscreen_renderer.h"
#include "sim_clients/mujoco_arm/scene_xml.h"
#include "sim_clients/mujoco_arm/suites.h"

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

// LIBERO records 256 px frames: every scene's buffer holds them, and no more.
TEST(OffscreenRendererTest, RendersLiberosTwoHundredFiftySixPixelFrames) {
  ArmRobot robot(ArmDesignByName("arm7"), "");
  OffscreenRenderer renderer(robot.model(), {kMaxImageSize, kMaxImageSize, false});
  std::vector<uint8_t> rgb;
  renderer.Render(robot.model(), robot.data(), "agentview", &rgb);
  ASSERT_EQ(kMaxImageSize, 256);
  ASSERT_EQ(rgb.size(), 256u * 256 * 3);
  // Drawn to the last row and column: the bottom-right corner is table, not an unwritten buffer.
  const uint8_t* corner = &rgb[(256 * 256 - 1) * 3];
  EXPECT_GT(corner[0], corner[2] + 30);
  EXPECT_THROW(OffscreenRenderer(robot.model(), {257, 257, false}), core::RuntimeError);
}

// The geom-id view names the cube's geom where the colour view shows red, and nothing elsewhere.
TEST(OffscreenRendererTest, GeomIdsNameTheGeomSeenAtEachPixel) {
  ArmRobot robot(
      ArmDesignByName("arm7"),
      "<body pos='0.05 0.1 0.03'><freejoint/>"
      "<geom name='cube' type='box' size='0.03 0.03 0.03' rgba='0.9 0.1 0.1 1'/></body>");
  const mjModel* m = robot.model();
  mjData* d = robot.data();
  OffscreenRenderer renderer(m, {128, 128, false});
  std::vector<uint8_t> rgb;
  std::vector<int> ids;
  renderer.Render(m, d, "agentview", &rgb);
  renderer.RenderGeomIds(m, d, "agentview", &ids);
  ASSERT_EQ(ids.size(), 128u * 128);
  const int cube = mj_name2id(m, mjOBJ_GEOM, "cube");
  int red = 0, reddish = 0, cube_px = 0, both = 0, background = 0;
  for (size_t i = 0; i < ids.size(); ++i) {
    const uint8_t* p = &rgb[3 * i];
    const bool is_red = p[0] > 120 && p[1] < 60 && p[2] < 60;
    red += is_red;
    cube_px += ids[i] == cube;
    both += is_red && ids[i] == cube;
    reddish += ids[i] == cube && p[0] > p[1] + 30 && p[0] > p[2] + 30;  // its shaded sides too
    background += ids[i] == -1;
    ASSERT_GE(ids[i], -1);
    ASSERT_LT(ids[i], m->ngeom);
  }
  EXPECT_GT(cube_px, 10);
  EXPECT_GE(both, red * 9 / 10) << "red pixels that are not the cube";
  EXPECT_GE(reddish, cube_px * 9 / 10) << "cube pixels that are not red";
  EXPECT_GT(background, 0) << "the dark background behind the table";
  // The colour view afterwards is the colour view again, not the segmentation's.
  std::vector<uint8_t> again;
  renderer.Render(m, d, "agentview", &again);
  EXPECT_EQ(again, rgb);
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

// The red cube's mean pixel position (x, y) in a frame.
std::pair<double, double> RedCentroid(const std::vector<uint8_t>& rgb, int width) {
  double sx = 0, sy = 0, n = 0;
  for (size_t i = 0; i < rgb.size(); i += 3) {
    if (rgb[i] > 120 && rgb[i + 1] < 60 && rgb[i + 2] < 60) {
      const auto p = static_cast<int>(i / 3);
      sx += p % width, sy += p / width, ++n;
    }
  }
  return {n > 0 ? sx / n : -1, n > 0 ? sy / n : -1};
}

// A displaced camera: no offset is the model's view; opposite turns move the scene opposite ways.
TEST(OffscreenRendererTest, CameraOffsetsTurnAndShiftTheView) {
  ArmRobot robot(ArmDesignByName("arm7"),
                 "<body pos='0.05 0.1 0.03'><freejoint/>"
                 "<geom type='box' size='0.03 0.03 0.03' rgba='0.9 0.1 0.1 1'/></body>");
  OffscreenRenderer renderer(robot.model(), {96, 96, false});
  std::vector<uint8_t> plain, still, frame;
  renderer.Render(robot.model(), robot.data(), "agentview", &plain);
  renderer.Render(robot.model(), robot.data(), "agentview", &still, CameraOffset{});
  EXPECT_EQ(plain, still);
  const auto [x0, y0] = RedCentroid(plain, 96);
  ASSERT_GE(x0, 0) << "the cube is not in view";
  auto centroid = [&](const CameraOffset& o) {
    renderer.Render(robot.model(), robot.data(), "agentview", &frame, o);
    EXPECT_NE(frame, plain);
    return RedCentroid(frame, 96);
  };
  CameraOffset left, right, down, up;
  left.yaw = 0.05, right.yaw = -0.05, down.pitch = 0.05, up.pitch = -0.05;
  const double dx_left = centroid(left).first - x0, dx_right = centroid(right).first - x0;
  EXPECT_LT(dx_left * dx_right, 0) << dx_left << " " << dx_right;
  EXPECT_GT(std::abs(dx_left), 1.0);
  const double dy_down = centroid(down).second - y0, dy_up = centroid(up).second - y0;
  EXPECT_LT(dy_down * dy_up, 0) << dy_down << " " << dy_up;
  CameraOffset shifted;
  shifted.shift = {0.03, 0.03, 0.03};
  centroid(shifted);  // differs from the plain frame
}

TEST(CameraMotionTest, BoundedSmoothAndFixedBySeed) {
  const CameraMotion none;
  EXPECT_EQ(none.At(1.5).yaw, 0);
  EXPECT_EQ(none.At(1.5).shift[2], 0);
  const CameraMotion a(1.0, 7), b(1.0, 7), c(1.0, 8);
  double moved = 0;
  for (double t = 0; t < 20; t += 0.05) {
    const CameraOffset o = a.At(t), next = a.At(t + 0.05);
    EXPECT_EQ(o.yaw, b.At(t).yaw);
    for (int i = 0; i < 3; ++i) {
      EXPECT_LE(std::abs(o.shift[i]), CameraMotion::kShift + 1e-12);
      // At most 0.6 Hz: under 2 pi 0.6 kShift 0.05 s of travel per frame.
      EXPECT_LT(std::abs(next.shift[i] - o.shift[i]), 0.006);
    }
    EXPECT_LE(std::abs(o.yaw), CameraMotion::kTurn + 1e-12);
    EXPECT_LE(std::abs(o.pitch), CameraMotion::kTurn + 1e-12);
    moved = std::max(moved, std::abs(o.shift[0]));
  }
  EXPECT_GT(moved, 0.3 * CameraMotion::kShift);  // it does wander
  EXPECT_NE(a.At(3.0).pitch, c.At(3.0).pitch);
}

// The mean pixel position (x, y) of pure green pixels, and their count.
std::array<double, 3> GreenBlob(const std::vector<uint8_t>& rgb, int width) {
  double sx = 0, sy = 0, n = 0;
  for (size_t i = 0; i < rgb.size(); i += 3) {
    if (rgb[i + 1] > 120 && rgb[i] < 60 && rgb[i + 2] < 60) {
      const auto p = static_cast<int>(i / 3);
      sx += p % width, sy += p / width, ++n;
    }
  }
  return {n > 0 ? sx / n : -1, n > 0 ? sy / n : -1, n};
}

// Glowing orange pixels: red high, green middling, blue low.
int OrangePixels(const std::vector<uint8_t>& rgb) {
  int n = 0;
  for (size_t i = 0; i + 2 < rgb.size(); i += 3)
    n += rgb[i] > 200 && rgb[i + 1] > 60 && rgb[i + 1] < 170 && rgb[i + 2] < 80;
  return n;
}

// The camera tells an on stove from an off one: the burner glows while the knob is on, and
// turning it off again gives the off frame back.
TEST(OffscreenRendererTest, AStoveThatIsOnGlows) {
  int task = -1;
  for (size_t t = 0; t < Suite("goal").size(); ++t)
    if (Suite("goal")[t].name == "turn_on_the_stove") task = static_cast<int>(t);
  ASSERT_GE(task, 0);
  ArmScene scene(ArmDesignByName("arm7"), Task("goal", task));
  scene.Reset(0);
  ArmRobot& robot = scene.robot();
  OffscreenRenderer renderer(robot.model(), {128, 128, false});
  std::vector<uint8_t> off, on, off_again;
  renderer.Render(robot.model(), robot.data(), "agentview", &off);
  const int knob = robot.model()->jnt_qposadr[scene.Joint("flat_stove_1_knob")];
  robot.data()->qpos[knob] = 1.0;
  mj_forward(robot.model(), robot.data());
  renderer.Render(robot.model(), robot.data(), "agentview", &on);
  robot.data()->qpos[knob] = 0.0;
  mj_forward(robot.model(), robot.data());
  renderer.Render(robot.model(), robot.data(), "agentview", &off_again);
  EXPECT_LT(OrangePixels(off), 5);
  EXPECT_GT(OrangePixels(on), 30) << "the burner is not glowing, or not in view";
  EXPECT_EQ(off_again, off);
}

TEST(OffscreenRendererTest, DistractorsAreDrawnWhereTheyAreAndLeaveNoTrace) {
  ArmRobot robot(ArmDesignByName("arm7"), "");
  OffscreenRenderer renderer(robot.model(), {96, 96, false});
  std::vector<uint8_t> plain, frame, again;
  renderer.Render(robot.model(), robot.data(), "agentview", &plain);
  EXPECT_EQ(GreenBlob(plain, 96)[2], 0) << "the empty scene has green already";
  VisualSphere s;
  s.pos = {0.0, -0.15, 0.03};
  s.radius = 0.03;
  s.rgba = {0.1f, 0.9f, 0.1f, 1.0f};
  renderer.Render(robot.model(), robot.data(), "agentview", &frame, {}, {s});
  const auto at_left = GreenBlob(frame, 96);
  EXPECT_GT(at_left[2], 10) << "the sphere is not in view";
  s.pos[1] = 0.15;  // the camera at +x looks along -x: world +y is image right
  renderer.Render(robot.model(), robot.data(), "agentview", &frame, {}, {s});
  const auto at_right = GreenBlob(frame, 96);
  EXPECT_GT(at_right[2], 10);
  EXPECT_GT(at_right[0], at_left[0] + 5) << at_left[0] << " " << at_right[0];
  // Drawn only: the next frame without it is the plain one, and the model has no new body.
  renderer.Render(robot.model(), robot.data(), "agentview", &again);
  EXPECT_EQ(again, plain);
}

TEST(DistractorsTest, BoundedMovingAndFixedBySeed) {
  EXPECT_TRUE(Distractors().At(2.0).empty());
  const Distractors a(3, 5), b(3, 5), c(3, 6);
  ASSERT_EQ(a.At(0).size(), 3u);
  double moved = 0;
  for (double t = 0; t < 20; t += 0.05) {
    const auto now = a.At(t), next = a.At(t + 0.05), same = b.At(t);
    for (size_t i = 0; i < now.size(); ++i) {
      EXPECT_EQ(now[i].pos, same[i].pos);
      EXPECT_LE(std::abs(now[i].pos[0]), Distractors::kReachX + 1e-12);
      EXPECT_LE(std::abs(now[i].pos[1]), Distractors::kReachY + 1e-12);
      EXPECT_DOUBLE_EQ(now[i].pos[2], now[i].radius);  // on the table top
      // At most 0.4 Hz and 15 cm: under 2 pi 0.4 0.15 0.05 s (1.9 cm) per 50 ms and axis.
      for (int k = 0; k < 2; ++k) EXPECT_LT(std::abs(next[i].pos[k] - now[i].pos[k]), 0.019);
      moved = std::max(moved, std::abs(now[i].pos[0] - a.At(0)[i].pos[0]));
    }
  }
  EXPECT_GT(moved, 0.05);  // they do wander
  EXPECT_NE(a.At(1.0)[0].pos, c.At(1.0)[0].pos);
  EXPECT_THROW(Distractors(Distractors::kMaxCount + 1, 1), core::ConfigError);
  EXPECT_THROW(Distractors(-1, 1), core::ConfigError);
  // The size factor scales radius and sway (the same phases and frequencies), and stays in reach.
  const Distractors big(3, 5, Distractors::kMaxScale);
  std::vector<std::array<double, 4>> span(3, {1e9, -1e9, 1e9, -1e9});  // min/max x, big then a
  for (double t = 0; t < 20; t += 0.05) {
    const auto plain = a.At(t), scaled = big.At(t);
    for (size_t i = 0; i < plain.size(); ++i) {
      EXPECT_DOUBLE_EQ(scaled[i].radius, Distractors::kMaxScale * plain[i].radius);
      EXPECT_LE(std::abs(scaled[i].pos[0]), Distractors::kReachX + 1e-12);
      EXPECT_LE(std::abs(scaled[i].pos[1]), Distractors::kReachY + 1e-12);
      span[i] = {std::min(span[i][0], scaled[i].pos[0]), std::max(span[i][1], scaled[i].pos[0]),
                 std::min(span[i][2], plain[i].pos[0]), std::max(span[i][3], plain[i].pos[0])};
    }
  }
  for (const auto& s : span) {
    EXPECT_NEAR(s[1] - s[0], Distractors::kMaxScale * (s[3] - s[2]), 1e-9);
  }
  EXPECT_EQ(big.scale(), Distractors::kMaxScale);
  EXPECT_THROW(Distractors(1, 1, 0.1), core::ConfigError);
  EXPECT_THROW(Distractors(1, 1, Distractors::kMaxScale + 0.1), core::ConfigError);
}

TEST(DistractorsTest, JumpModeHopsBetweenSixteenSpotsAndForgetsWithinASecond) {
  using Motion = Distractors::Motion;
  const Distractors sway(3, 5), jump(3, 5, 1.0, Motion::kJump), again(3, 5, 1.0, Motion::kJump);
  const Distractors other(3, 6, 1.0, Motion::kJump);
  EXPECT_EQ(jump.motion(), Motion::kJump);
  EXPECT_EQ(sway.motion(), Motion::kSway);
  const double step = 0.01, span = 30;
  std::vector<std::set<std::pair<double, double>>> spots(3);
  std::vector<int> hops(3, 0);
  int same_after_a_second = 0, pairs = 0, differs_from_other = 0;
  for (double t = 0; t < span; t += step) {
    const auto now = jump.At(t), next = jump.At(t + step), later = jump.At(t + 1.0);
    ASSERT_EQ(now.size(), 3u);
    EXPECT_EQ(now[0].pos, again.At(t)[0].pos);
    if (now[0].pos != other.At(t)[0].pos) ++differs_from_other;
    for (size_t i = 0; i < now.size(); ++i) {
      EXPECT_DOUBLE_EQ(now[i].radius, sway.At(t)[i].radius);  // the same spheres, moved otherwise
      EXPECT_DOUBLE_EQ(now[i].pos[2], now[i].radius);
      // A cell centre of the 4 x 4 grid: x in {+-1/8, +-3/8} of 2 kReachX, y likewise.
      for (int a = 0; a < 2; ++a) {
        const double reach = a == 0 ? Distractors::kReachX : Distractors::kReachY;
        const double cell = (now[i].pos[a] / reach + 1) / 2 * 4 - 0.5;
        EXPECT_NEAR(cell, std::round(cell), 1e-9);
        EXPECT_LE(std::abs(now[i].pos[a]), reach);
      }
      spots[i].insert({now[i].pos[0], now[i].pos[1]});
      if (next[i].pos != now[i].pos) ++hops[i];
      same_after_a_second += later[i].pos == now[i].pos;
      ++pairs;
    }
  }
  for (int i = 0; i < 3; ++i) {
    EXPECT_GE(spots[i].size(), 14u) << i;  // 16 spots, each dwell a fresh draw
    // One dwell of 0.3-0.6 s per spot; a draw repeats its spot 1 time in 16.
    EXPECT_GE(hops[i], static_cast<int>(span / Distractors::kMaxDwell * 0.8)) << i;
    EXPECT_LE(hops[i], static_cast<int>(span / Distractors::kMinDwell) + 1) << i;
  }
  // A frame pair a second apart shares a sphere's spot only by chance (1 in 16).
  EXPECT_LT(same_after_a_second, pairs / 8);
  EXPECT_GT(differs_from_other, static_cast<int>(span / step) / 2);
  EXPECT_EQ(Distractors::MotionFromName("jump", "--distractor-motion"), Motion::kJump);
  EXPECT_EQ(Distractors::MotionFromName("sway", "--distractor-motion"), Motion::kSway);
  try {
    (void)Distractors::MotionFromName("hop", "--distractor-motion");
    ADD_FAILURE() << "no error for an unknown motion";
  } catch (const core::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("--distractor-motion"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("hop"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace anyact::sim::arm
