// World::Drive (a velocity-commanded base in the navigation houses) and the pursuit expert that
// drives it along the shortest path.
#include "sim_clients/planar_nav/pursuit_expert.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "sim_clients/planar_nav/house.h"
#include "tests/support/free_point.h"

namespace anyact::sim::nav {
namespace {

constexpr double kPeriod = 0.2;  // 5 Hz

TEST(WorldDriveTest, MovesAtTheCommandedVelocityAndStopsAtWalls) {
  House house(3);
  std::mt19937_64 rng(5);
  const Vec2 p = FreePoint(house.world, rng, 0.3);
  // Straight: 0.5 m/s for one period covers 0.1 m along the heading.
  house.world.Reset({p, 0.0});
  EXPECT_FALSE(house.world.Drive(0.5, 0.0, kPeriod));
  EXPECT_NEAR(house.world.pose().position.x - p.x, 0.1, 1e-3);
  EXPECT_NEAR(house.world.pose().position.y - p.y, 0.0, 1e-4);
  // Turning in place: the heading changes by angular x time, the position not at all.
  const Vec2 q = house.world.pose().position;
  EXPECT_FALSE(house.world.Drive(0.0, 1.0, kPeriod));
  EXPECT_NEAR(house.world.pose().yaw, 0.2, 1e-9);
  EXPECT_NEAR(Distance(house.world.pose().position, q), 0.0, 1e-6);
  // An arc is not reported as blocked, though its chord is shorter than its length.
  EXPECT_FALSE(house.world.Drive(0.3, 1.5, kPeriod));
  // Into a wall: blocked sooner or later, and never through it.
  bool blocked = false;
  for (int i = 0; i < 400 && !blocked; ++i) blocked = house.world.Drive(1.0, 0.0, kPeriod);
  EXPECT_TRUE(blocked);
  EXPECT_TRUE(house.world.plan().bounds.Contains(house.world.pose().position));
}

// The pursuit expert reaches the goal, driving forward only, without jerking its turn rate.
TEST(PursuitExpertTest, ReachesTheGoalOnSmoothArcs) {
  int episodes = 0, reached = 0;
  double jerk = 0;
  long steps = 0;
  for (uint64_t seed = 1; seed <= 8; ++seed) {
    House house(seed);
    std::mt19937_64 rng(seed * 13);
    for (int k = 0; k < 6; ++k) {
      const Vec2 start = FreePoint(house.world, rng, 0.3), goal = FreePoint(house.world, rng, 0.3);
      if (Distance(start, goal) < 3) continue;  // R2R's goals are 5-20 m away
      house.world.Reset({start, std::uniform_real_distribution<double>(-3.14, 3.14)(rng)});
      PursuitExpert expert;
      expert.Start(house, goal);
      bool blocked = false;
      double last_angular = 0;
      for (int step = 0; step < 600; ++step) {
        const VelocityCommand c = expert.Next(house.world, blocked);
        if (c.stop) break;
        ASSERT_GE(c.linear, 0.0);
        ASSERT_LE(c.linear, PursuitParams().max_linear + 1e-12);
        ASSERT_LE(std::abs(c.angular), PursuitParams().max_angular + 1e-12);
        jerk += std::abs(c.angular - last_angular);
        last_angular = c.angular;
        ++steps;
        blocked = house.world.Drive(c.linear, c.angular, kPeriod);
      }
      ++episodes;
      reached += Distance(house.world.pose().position, goal) < 0.3;
    }
  }
  ASSERT_GT(episodes, 20);
  EXPECT_GE(reached, episodes - 1) << reached << " of " << episodes;
  // On average the turn rate changes by less than a fifth of its range per step.
  EXPECT_LT(jerk / steps, 0.2 * PursuitParams().max_angular) << jerk / steps;
}

}  // namespace
}  // namespace anyact::sim::nav
