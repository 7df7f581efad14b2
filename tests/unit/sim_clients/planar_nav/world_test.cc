// The house generator, the agent's physics and the camera: determinism, realism of the layout,
// and that the agent never passes through a wall.

#include <numbers>
#include <random>
#include <set>

#include <gtest/gtest.h>

#include "sim_clients/planar_nav/camera.h"
#include "sim_clients/planar_nav/world.h"

namespace anyact::sim::nav {
namespace {

// A reproducible walk that mostly goes forward, like an oracle's action mix.
std::vector<Action> RandomActions(uint64_t seed, int n) {
  std::mt19937_64 rng(seed);
  std::discrete_distribution<int> pick({0, 68, 16, 16});
  std::vector<Action> a;
  for (int i = 0; i < n; ++i) a.push_back(static_cast<Action>(pick(rng)));
  return a;
}

Pose HallwayStart(const FloorPlan& plan) { return {plan.rooms[0].bounds.Center(), 0}; }

TEST(FloorPlanTest, SameSeedGivesTheSameHouse) {
  const FloorPlan a = GenerateFloorPlan(7), b = GenerateFloorPlan(7), c = GenerateFloorPlan(8);
  ASSERT_EQ(a.walls.size(), b.walls.size());
  for (size_t i = 0; i < a.walls.size(); ++i) {
    EXPECT_EQ(a.walls[i].a, b.walls[i].a);
    EXPECT_EQ(a.walls[i].b, b.walls[i].b);
  }
  ASSERT_EQ(a.furniture.size(), b.furniture.size());
  for (size_t i = 0; i < a.furniture.size(); ++i)
    EXPECT_EQ(a.furniture[i].center, b.furniture[i].center);
  EXPECT_FALSE(a.rooms[1].bounds.max == c.rooms[1].bounds.max);
}

TEST(FloorPlanTest, HousesHaveRealRoomsDoorsAndFurniture) {
  for (uint64_t seed = 1; seed <= 50; ++seed) {
    const FloorPlan plan = GenerateFloorPlan(seed);
    SCOPED_TRACE("seed " + std::to_string(seed));
    ASSERT_GE(plan.rooms.size(), 5u);
    EXPECT_EQ(plan.rooms[0].type, RoomType::kHallway);
    std::set<RoomType> types;
    std::set<int> doored;
    for (const Door& d : plan.doors) {
      if (d.room_a == 0) doored.insert(d.room_b);
    }
    for (size_t i = 1; i < plan.rooms.size(); ++i) {
      const Room& r = plan.rooms[i];
      types.insert(r.type);
      // Real homes: rooms of 2.5 to 9 metres a side.
      EXPECT_GE(std::min(r.bounds.Width(), r.bounds.Height()), 2.5) << r.name;
      EXPECT_LE(std::max(r.bounds.Width(), r.bounds.Height()), 9.5) << r.name;
      EXPECT_TRUE(doored.count(static_cast<int>(i))) << r.name << " has no door to the hallway";
    }
    for (RoomType t :
         {RoomType::kKitchen, RoomType::kLivingRoom, RoomType::kBathroom, RoomType::kBedroom}) {
      EXPECT_TRUE(types.count(t)) << RoomTypeName(t);
    }
    for (const Furniture& f : plan.furniture) {
      const Rect& room = plan.rooms[f.room].bounds;
      EXPECT_TRUE(room.Contains(f.center - f.half_size) && room.Contains(f.center + f.half_size))
          << f.name << " sticks out of " << plan.rooms[f.room].name;
      EXPECT_GT(f.height, 0);
    }
    EXPECT_GE(plan.furniture.size(), plan.rooms.size());
  }
}

TEST(WorldTest, SameSeedSameActionsSameFinalState) {
  uint64_t start = 0;
  auto run = [&start](uint64_t seed) {
    const FloorPlan plan = GenerateFloorPlan(seed);
    World world(plan);
    world.Reset(HallwayStart(plan));
    start = world.StateHash();
    for (Action a : RandomActions(seed, 500)) world.Step(a);
    return world.StateHash();
  };
  const uint64_t a = run(11);
  EXPECT_NE(a, start) << "500 steps left the state where it started: equal hashes prove nothing";
  EXPECT_EQ(run(11), a);
  EXPECT_NE(run(12), a);
}

TEST(WorldTest, ForwardMovesAQuarterMetreAndTurnsAreFifteenDegrees) {
  const FloorPlan plan = GenerateFloorPlan(3);
  World world(plan);
  world.Reset(HallwayStart(plan));
  const Vec2 p0 = world.pose().position;
  EXPECT_FALSE(world.Step(Action::kMoveForward));
  EXPECT_NEAR(world.pose().position.x - p0.x, 0.25, 1e-3);
  EXPECT_NEAR(world.pose().position.y - p0.y, 0.0, 1e-4);
  world.Step(Action::kTurnLeft);
  EXPECT_NEAR(world.pose().yaw, std::numbers::pi / 12, 1e-12);
  world.Step(Action::kTurnRight);
  world.Step(Action::kTurnRight);
  EXPECT_NEAR(world.pose().yaw, -std::numbers::pi / 12, 1e-12);
  const Pose before = world.pose();
  world.Step(Action::kStop);
  EXPECT_EQ(world.pose().position, before.position);
}

TEST(WorldTest, BlockedMovesSlideAlongTheWall) {
  const FloorPlan plan = GenerateFloorPlan(3);
  World world(plan);
  const Rect hall = plan.rooms[0].bounds;
  // 30 degrees into the hallway's south wall, from 0.3 m above it.
  world.Reset({{hall.min.x + 0.6, hall.min.y + 0.3}, -std::numbers::pi / 6});
  for (int i = 0; i < 6; ++i) world.Step(Action::kMoveForward);
  const Pose p = world.pose();
  EXPECT_GT(p.position.x - (hall.min.x + 0.6), 0.9);  // kept moving along the wall
  EXPECT_GT(p.position.y, hall.min.y + 0.1 - 1e-2);   // but never into it
}

TEST(WorldTest, TheAgentNeverPassesThroughAWall) {
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    const FloorPlan plan = GenerateFloorPlan(seed);
    World world(plan);
    world.Reset(HallwayStart(plan));
    Vec2 previous = world.pose().position;
    for (Action a : RandomActions(seed * 31, 1500)) {
      world.Step(a);
      const Vec2 p = world.pose().position;
      for (const Wall& w : plan.walls) {
        ASSERT_FALSE(SegmentsCross(previous, p, w.a, w.b)) << "seed " << seed << " crossed a wall";
      }
      ASSERT_TRUE(world.IsFree(p, -0.02))
          << "seed " << seed << " overlaps an obstacle at " << p.x << ", " << p.y;
      previous = p;
    }
  }
}

TEST(CameraTest, SeesCeilingWallsAndTheRoomsFloor) {
  const FloorPlan plan = GenerateFloorPlan(3);
  World world(plan);
  CameraParams cp;
  cp.depth = true;
  Camera camera(cp);
  const Pose pose = HallwayStart(plan);
  Frame f;
  camera.Render(world, pose, &f);
  ASSERT_EQ(f.rgb.size(), 128u * 128 * 3);
  // The bottom row at the centre is the hallway's floor, shaded by distance.
  const uint8_t* bottom = &f.rgb[(127 * 128 + 64) * 3];
  const Rgb floor = plan.rooms[0].floor;
  EXPECT_LE(bottom[0], floor.r);
  EXPECT_GT(bottom[0], floor.r / 2);
  // Along the optical axis, the depth at the horizon is the distance to the wall ahead.
  std::vector<RayHit> hits;
  world.CastRay(pose.position, pose.yaw, 30, &hits);
  ASSERT_FALSE(hits.empty());
  EXPECT_NEAR(f.depth[64 * 128 + 64], hits.front().distance, 0.05);
  // Looking down the hallway, the top of the centre column is ceiling.
  EXPECT_EQ(f.rgb[64 * 3], 235);
}

}  // namespace
}  // namespace anyact::sim::nav
