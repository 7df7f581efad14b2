// Geodesic distances around walls and furniture, and the shortest-path expert that follows them.

#include <random>

#include <gtest/gtest.h>

#include "sim_clients/planar_nav/expert.h"
#include "sim_clients/planar_nav/metrics.h"
#include "tests/support/free_point.h"

namespace anyact::sim::nav {
namespace {

double PolylineLength(const std::vector<Vec2>& p) {
  double len = 0;
  for (size_t i = 1; i < p.size(); ++i) len += Distance(p[i - 1], p[i]);
  return len;
}

// A free point in a random room, away from walls.
TEST(GeodesicTest, StraightLineOfSightIsEuclidean) {
  const FloorPlan plan = GenerateFloorPlan(3);
  NavGraph graph(plan);
  const Rect hall = plan.rooms[0].bounds;
  const Vec2 a{hall.min.x + 0.5, hall.Center().y}, b{hall.max.x - 0.5, hall.Center().y};
  GeodesicField field(graph, b);
  EXPECT_DOUBLE_EQ(field.DistanceFrom(a), Distance(a, b));
}

TEST(GeodesicTest, PathsGoThroughDoorsAndMatchTheirDistance) {
  for (uint64_t seed = 1; seed <= 10; ++seed) {
    const FloorPlan plan = GenerateFloorPlan(seed);
    World world(plan);
    NavGraph graph(plan);
    std::mt19937_64 rng(seed);
    for (int k = 0; k < 10; ++k) {
      const Vec2 a = FreePoint(world, rng), b = FreePoint(world, rng);
      GeodesicField field(graph, b);
      const double d = field.DistanceFrom(a);
      ASSERT_LT(d, kUnreachable) << "seed " << seed << ": every room is reachable";
      EXPECT_GE(d, Distance(a, b) - 1e-9);
      const std::vector<Vec2> path = field.PathFrom(a);
      EXPECT_NEAR(PolylineLength(path), d, 1e-9);
      for (size_t i = 1; i < path.size(); ++i) {
        for (const Wall& w : plan.walls) {
          ASSERT_FALSE(SegmentsCross(path[i - 1], path[i], w.a, w.b)) << "path crosses a wall";
        }
      }
    }
  }
}

TEST(ExpertTest, ReachesEveryGoalOnANearlyShortestPath) {
  MetricsSummary summary;
  for (uint64_t seed = 1; seed <= 10; ++seed) {
    const FloorPlan plan = GenerateFloorPlan(seed);
    World world(plan);
    NavGraph graph(plan), expert_graph(plan, ExpertGeodesicParams());
    std::mt19937_64 rng(seed * 7);
    for (int k = 0; k < 10; ++k) {
      const Vec2 start = FreePoint(world, rng), goal = FreePoint(world, rng);
      GeodesicField field(graph, goal);  // the agent's disc exactly, for the metrics
      world.Reset({start, std::uniform_real_distribution<double>(-3.14, 3.14)(rng)});
      const Rollout r = RunExpert(&world, GeodesicField(expert_graph, goal));
      EpisodeInput in;
      in.positions = r.positions;
      in.stop_called = r.stopped;
      in.geodesic = [&](Vec2 p) { return field.DistanceFrom(p); };
      in.reference_path = field.PathFrom(start);
      const EpisodeMetrics m = ComputeEpisodeMetrics(in);
      EXPECT_EQ(m.success, 1.0) << "seed " << seed << " pair " << k << " NE " << m.navigation_error;
      EXPECT_LT(m.navigation_error, 0.25);
      summary.Add(m);
    }
  }
  const MetricsMeans means = summary.Means();
  EXPECT_EQ(means.success, 1.0);
  EXPECT_GE(means.spl, 0.95) << "mean SPL " << means.spl;
}

// The expert walks as a person does: mostly forward (R2R's oracle paths are about 68% forward),
// rarely a turn, one step and the opposite turn (it once zigzagged in 99% of episodes).
TEST(ExpertTest, WalksMostlyForwardWithoutZigzags) {
  ActionMix mix;
  for (uint64_t seed = 1; seed <= 10; ++seed) {
    const FloorPlan plan = GenerateFloorPlan(seed);
    World world(plan);
    NavGraph expert_graph(plan, ExpertGeodesicParams());
    std::mt19937_64 rng(seed * 11);
    for (int k = 0; k < 10; ++k) {
      const Vec2 start = FreePoint(world, rng), goal = FreePoint(world, rng);
      if (Distance(start, goal) < 3) continue;  // R2R's goals are 5-20 m away
      world.Reset({start, std::uniform_real_distribution<double>(-3.14, 3.14)(rng)});
      mix.Add(RunExpert(&world, GeodesicField(expert_graph, goal)));
    }
  }
  ASSERT_GT(mix.episodes, 30);
  EXPECT_GE(static_cast<double>(mix.forward) / mix.actions(), 0.6);
  EXPECT_LE(static_cast<double>(mix.zigzag_episodes) / mix.episodes, 0.4)
      << mix.zigzag_episodes << " of " << mix.episodes;
}

}  // namespace
}  // namespace anyact::sim::nav
