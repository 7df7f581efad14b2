// The walkers drawn beside the agent: reproducible from their seed, placed by time alone in the
// agent's frame, and drawn by the camera in depth order with the walls.

#include "sim_clients/planar_nav/walkers.h"

#include <cmath>
#include <numbers>
#include <utility>

#include <gtest/gtest.h>

#include "core/error.h"
#include "sim_clients/planar_nav/camera.h"
#include "sim_clients/planar_nav/world.h"

namespace anyact::sim::nav {
namespace {

// A pillar's place as the agent at `pose` sees it: bearing from the optical axis and distance.
std::pair<double, double> Seen(const Pillar& p, const Pose& pose) {
  const Vec2 d = p.centre - pose.position;
  const double bearing = std::remainder(std::atan2(d.y, d.x) - pose.yaw, 2 * std::numbers::pi);
  return {bearing, Norm(d)};
}

size_t PixelsThatDiffer(const Frame& a, const Frame& b) {
  size_t n = 0;
  for (size_t i = 0; i < a.rgb.size(); i += 3) {
    n += a.rgb[i] != b.rgb[i] || a.rgb[i + 1] != b.rgb[i + 1] || a.rgb[i + 2] != b.rgb[i + 2];
  }
  return n;
}

TEST(WalkersTest, TheSeedNamesThePathsAndTheCountIsChecked) {
  const Pose pose{{1, 2}, 0.3};
  const auto a = Walkers(3, 7).At(2.5, pose), b = Walkers(3, 7).At(2.5, pose);
  const auto c = Walkers(3, 8).At(2.5, pose);
  ASSERT_EQ(a.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(a[i].centre, b[i].centre);
    EXPECT_EQ(a[i].radius, b[i].radius);
    EXPECT_NE(a[i].centre, c[i].centre);
  }
  EXPECT_TRUE(Walkers().At(1, pose).empty());
  EXPECT_THROW(Walkers(Walkers::kMaxCount + 1, 7), core::ConfigError);
  EXPECT_THROW(Walkers(-1, 7), core::ConfigError);
}

TEST(WalkersTest, WhereTheAgentSeesThemDependsOnTimeNotOnItsPose) {
  const Walkers w(4, 11);
  const Pose here{{0, 0}, 0}, there{{5, -3}, 2.0};
  for (double t : {0.0, 0.6, 3.2}) {
    const auto a = w.At(t, here), b = w.At(t, there);
    for (int i = 0; i < 4; ++i) {
      const auto [bearing, distance] = Seen(a[i], here);
      EXPECT_NEAR(Seen(b[i], there).first, bearing, 1e-9);
      EXPECT_NEAR(Seen(b[i], there).second, distance, 1e-9);
      EXPECT_LE(std::abs(bearing), Walkers::kMaxBearingDeg * std::numbers::pi / 180 + 1e-9);
      EXPECT_GE(distance, Walkers::kMinDistance);
      EXPECT_LE(distance, Walkers::kMaxDistance);
    }
  }
  // They move on their own: one second later each has gone somewhere else.
  const auto now = w.At(1.0, here), later = w.At(2.0, here);
  for (int i = 0; i < 4; ++i) EXPECT_GT(Distance(now[i].centre, later[i].centre), 0.01);
}

TEST(WalkersTest, TheCameraDrawsAPillarInFrontOfTheWallAndHidesOneBehindIt) {
  const FloorPlan plan = GenerateFloorPlan(3);
  World world(plan);
  CameraParams cp;
  cp.depth = true;
  const Camera camera(cp);
  const Pose pose{plan.rooms[0].bounds.Center(), 0};  // down the hallway
  std::vector<RayHit> hits;
  world.CastRay(pose.position, pose.yaw, 30, &hits);
  ASSERT_FALSE(hits.empty());
  const double wall = hits.front().distance;
  ASSERT_GT(wall, 2.0);
  Frame empty, near, behind;
  camera.Render(world, pose, &empty);
  const Pillar in_front{pose.position + Vec2{1.0, 0}, 0.25, 1.7, {240, 25, 100}};
  camera.Render(world, pose, &near, {in_front});
  EXPECT_NEAR(near.depth[64 * 128 + 64], 0.75, 0.02);  // its near face, 1 m - 0.25 m away
  const uint8_t* px = &near.rgb[(64 * 128 + 64) * 3];
  EXPECT_GT(px[0], 2 * px[1]);  // red over green: the pillar's colour, shaded
  EXPECT_GT(PixelsThatDiffer(empty, near), 500u);
  const Pillar hidden{pose.position + Vec2{wall + 1.0, 0}, 0.25, 1.7, {240, 25, 100}};
  camera.Render(world, pose, &behind, {hidden});
  EXPECT_EQ(PixelsThatDiffer(empty, behind), 0u);
}

TEST(WalkersTest, FramesChangeWhileTheAgentStandsStill) {
  const FloorPlan plan = GenerateFloorPlan(3);
  World world(plan);
  const Camera camera;
  const Pose pose{plan.rooms[0].bounds.Center(), 0};
  const Walkers w(3, 5);
  Frame a, b, still_a, still_b;
  camera.Render(world, pose, &a, w.At(0.0, pose));
  camera.Render(world, pose, &b, w.At(1.0, pose));
  camera.Render(world, pose, &still_a);
  camera.Render(world, pose, &still_b);
  EXPECT_EQ(PixelsThatDiffer(still_a, still_b), 0u);
  EXPECT_GT(PixelsThatDiffer(a, b), 200u);  // of 16,384
}

}  // namespace
}  // namespace anyact::sim::nav
