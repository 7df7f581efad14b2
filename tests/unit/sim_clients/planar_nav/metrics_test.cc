#include "sim_clients/planar_nav/metrics.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

namespace anyact::sim::nav {
namespace {

constexpr double kTol = 1e-9;

// Open floor: the geodesic distance is the Euclidean distance to the goal.
GeodesicFn EuclideanTo(Vec2 goal) {
  return [goal](Vec2 p) { return std::hypot(p.x - goal.x, p.y - goal.y); };
}

// Goal (10, 0), expert path along the x axis.
EpisodeInput Episode(std::vector<Vec2> positions, bool stop_called) {
  return EpisodeInput{
      std::move(positions), stop_called, EuclideanTo({10, 0}), {{0, 0}, {5, 0}, {10, 0}}};
}

TEST(NavMetricsTest, StopsShort) {
  // STOP at (6, 0), 4 m from the goal; STOP's step repeats the last position.
  const EpisodeMetrics m =
      ComputeEpisodeMetrics(Episode({{0, 0}, {2, 0}, {4, 0}, {6, 0}, {6, 0}}, true));
  EXPECT_DOUBLE_EQ(m.navigation_error, 4.0);
  EXPECT_DOUBLE_EQ(m.oracle_navigation_error, 4.0);
  EXPECT_DOUBLE_EQ(m.success, 0.0);
  EXPECT_DOUBLE_EQ(m.oracle_success, 0.0);
  EXPECT_DOUBLE_EQ(m.trajectory_length, 6.0);
  EXPECT_DOUBLE_EQ(m.spl, 0.0);
  EXPECT_EQ(m.steps_taken, 4u);
  // Q = (0,0),(2,0),(4,0),(6,0) vs R = (0,0),(5,0),(10,0). By hand, rows q, columns r:
  //   d = [0 5 10; 2 3 8; 4 1 6; 6 1 4]
  //   D = [0 5 15; 2 3 11; 6 3 9; 12 4 7]  ->  DTW = 7, nDTW = exp(-7 / (3 * 3)).
  EXPECT_NEAR(m.ndtw, std::exp(-7.0 / 9.0), kTol);
  EXPECT_DOUBLE_EQ(m.sdtw, 0.0);
}

TEST(NavMetricsTest, OvershootPassesWithinOneMetreThenStopsFarther) {
  // Distances 10, 5, 1, 3, 3.5: oracle success at (9, 0), STOP 3.5 m away.
  const EpisodeMetrics m =
      ComputeEpisodeMetrics(Episode({{0, 0}, {5, 0}, {9, 0}, {13, 0}, {13.5, 0}}, true));
  EXPECT_DOUBLE_EQ(m.navigation_error, 3.5);
  EXPECT_DOUBLE_EQ(m.oracle_navigation_error, 1.0);
  EXPECT_DOUBLE_EQ(m.success, 0.0);
  EXPECT_DOUBLE_EQ(m.oracle_success, 1.0);
  EXPECT_DOUBLE_EQ(m.trajectory_length, 13.5);
  EXPECT_DOUBLE_EQ(m.spl, 0.0);
  EXPECT_DOUBLE_EQ(m.sdtw, 0.0);
}

TEST(NavMetricsTest, SuccessWithDetourGivesSplBelowOne) {
  // (0,0) -> (3,4) -> (6,0) -> (8,0), then STOP 2 m from the goal.
  // TL = 5 + 5 + 2 = 12, l = 10, SPL = 10 / max(10, 12) = 5/6.
  const EpisodeMetrics m =
      ComputeEpisodeMetrics(Episode({{0, 0}, {3, 4}, {6, 0}, {8, 0}, {8, 0}}, true));
  EXPECT_DOUBLE_EQ(m.navigation_error, 2.0);
  EXPECT_DOUBLE_EQ(m.success, 1.0);
  EXPECT_DOUBLE_EQ(m.oracle_success, 1.0);
  EXPECT_NEAR(m.trajectory_length, 12.0, kTol);
  EXPECT_NEAR(m.spl, 10.0 / 12.0, kTol);
  EXPECT_NEAR(m.sdtw, m.ndtw, kTol);
  EXPECT_GT(m.ndtw, 0.0);
}

TEST(NavMetricsTest, StraightSuccessHasSplOne) {
  // TL = 8 < l = 10: the max() keeps SPL at 1, never above.
  const EpisodeMetrics m = ComputeEpisodeMetrics(Episode({{0, 0}, {4, 0}, {8, 0}, {8, 0}}, true));
  EXPECT_DOUBLE_EQ(m.success, 1.0);
  EXPECT_DOUBLE_EQ(m.spl, 1.0);
}

TEST(NavMetricsTest, TimeoutInsideRadiusIsNotSuccess) {
  const EpisodeMetrics m = ComputeEpisodeMetrics(Episode({{0, 0}, {4, 0}, {8, 0}}, false));
  EXPECT_DOUBLE_EQ(m.navigation_error, 2.0);
  EXPECT_DOUBLE_EQ(m.success, 0.0);
  EXPECT_DOUBLE_EQ(m.oracle_success, 1.0);
  EXPECT_DOUBLE_EQ(m.spl, 0.0);
  EXPECT_DOUBLE_EQ(m.sdtw, 0.0);
  EXPECT_EQ(m.steps_taken, 2u);
}

TEST(NavMetricsTest, ExactlyAtSuccessDistanceIsNotSuccess) {
  const EpisodeMetrics m = ComputeEpisodeMetrics(Episode({{0, 0}, {7, 0}, {7, 0}}, true));
  EXPECT_DOUBLE_EQ(m.navigation_error, 3.0);
  EXPECT_DOUBLE_EQ(m.success, 0.0);
  EXPECT_DOUBLE_EQ(m.oracle_success, 0.0);
  const EpisodeMetrics inside = ComputeEpisodeMetrics(Episode({{0, 0}, {7.5, 0}, {7.5, 0}}, true));
  EXPECT_DOUBLE_EQ(inside.success, 1.0);
}

TEST(NavMetricsTest, UsesGeodesicNotEuclideanDistance) {
  // A wall forces a 1.5 m detour: at (8, 0) the goal is 2 m away in a line but 3.5 m to walk.
  EpisodeInput e = Episode({{0, 0}, {4, 0}, {8, 0}, {8, 0}}, true);
  e.geodesic = [](Vec2 p) { return std::hypot(p.x - 10, p.y) + 1.5; };
  const EpisodeMetrics m = ComputeEpisodeMetrics(e);
  EXPECT_DOUBLE_EQ(m.navigation_error, 3.5);
  EXPECT_DOUBLE_EQ(m.success, 0.0);
  // A larger radius makes it a success; l = 11.5 > TL = 8 so SPL = 1.
  const EpisodeMetrics wide = ComputeEpisodeMetrics(e, {.success_distance = 4.0});
  EXPECT_DOUBLE_EQ(wide.success, 1.0);
  EXPECT_DOUBLE_EQ(wide.spl, 1.0);
}

TEST(NavMetricsTest, StartOnGoalWithoutMotionHasSplOfSuccess) {
  EpisodeInput e = Episode({{10, 0}, {10, 0}}, true);
  const EpisodeMetrics m = ComputeEpisodeMetrics(e);
  EXPECT_DOUBLE_EQ(m.trajectory_length, 0.0);
  EXPECT_DOUBLE_EQ(m.spl, 1.0);
  e.stop_called = false;
  EXPECT_DOUBLE_EQ(ComputeEpisodeMetrics(e).spl, 0.0);
}

TEST(NavMetricsTest, NdtwOfIdenticalPathsIsOne) {
  const std::vector<Vec2> path = {{0, 0}, {1, 2}, {3, 3}, {4, 1}};
  EpisodeInput e{path, true, EuclideanTo({4, 1}), path};
  const EpisodeMetrics m = ComputeEpisodeMetrics(e);
  EXPECT_DOUBLE_EQ(DtwDistance(path, path), 0.0);
  EXPECT_DOUBLE_EQ(m.ndtw, 1.0);
  EXPECT_DOUBLE_EQ(m.sdtw, 1.0);
}

TEST(NavMetricsTest, NdtwOfPathShiftedOneMetreSideways) {
  // Q = (0,1),(1,1),(2,1), R = (0,0),(1,0),(2,0); d(q_i, r_j) = sqrt((i - j)^2 + 1):
  //   d = [1 √2 √5; √2 1 √2; √5 √2 1]
  //   D = [1, 1+√2, 1+√2+√5; 1+√2, 2, 2+√2; 1+√2+√5, 2+√2, 3]  ->  DTW = 3 (the diagonal).
  const std::vector<Vec2> q = {{0, 1}, {1, 1}, {2, 1}};
  const std::vector<Vec2> r = {{0, 0}, {1, 0}, {2, 0}};
  EXPECT_NEAR(DtwDistance(q, r), 3.0, kTol);
  const EpisodeMetrics m = ComputeEpisodeMetrics({q, false, EuclideanTo({2, 0}), r});
  EXPECT_NEAR(m.ndtw, std::exp(-3.0 / (3 * 3.0)), kTol);
}

TEST(NavMetricsTest, DtwOfPathsOfDifferentLengths) {
  // One point against three: every r_j matches q_0, cost 1 + 1 + 1.
  EXPECT_NEAR(DtwDistance({{1, 1}}, {{0, 1}, {1, 0}, {2, 1}}), 3.0, kTol);
}

TEST(NavMetricsTest, ConsecutiveDuplicatesDoNotChangeNdtw) {
  const std::vector<Vec2> r = {{0, 0}, {1, 0}, {2, 0}};
  const std::vector<Vec2> clean = {{0, 1}, {1, 1}, {2, 1}};
  const std::vector<Vec2> repeated = {{0, 1}, {0, 1}, {1, 1}, {1, 1}, {1, 1}, {2, 1}, {2, 1}};
  // Kept duplicates would each add at least 1 m to the DTW cost.
  EXPECT_GT(DtwDistance(repeated, r), DtwDistance(clean, r) + 1.0);
  const std::vector<Vec2> q = RemoveConsecutiveDuplicates(repeated);
  ASSERT_EQ(q.size(), 3u);
  const EpisodeMetrics a = ComputeEpisodeMetrics({clean, true, EuclideanTo({2, 0}), r});
  const EpisodeMetrics b = ComputeEpisodeMetrics({repeated, true, EuclideanTo({2, 0}), r});
  EXPECT_DOUBLE_EQ(a.ndtw, b.ndtw);
  EXPECT_NEAR(b.ndtw, std::exp(-1.0 / 3.0), kTol);
  EXPECT_DOUBLE_EQ(a.trajectory_length, b.trajectory_length);
  EXPECT_EQ(b.steps_taken, 6u);
}

TEST(NavMetricsTest, RemoveConsecutiveDuplicatesKeepsRevisits) {
  const std::vector<Vec2> q = RemoveConsecutiveDuplicates({{0, 0}, {1, 0}, {1, 0}, {0, 0}});
  ASSERT_EQ(q.size(), 3u);
  EXPECT_DOUBLE_EQ(q[2].x, 0.0);
}

TEST(NavMetricsTest, OracleStopIndexIsFirstStepInsideRadius) {
  const GeodesicFn geo = EuclideanTo({10, 0});
  // Distances 10, 5, 1, 3, 3.5: first below 3 m at t = 2.
  const std::vector<Vec2> overshoot = {{0, 0}, {5, 0}, {9, 0}, {13, 0}, {13.5, 0}};
  EXPECT_EQ(OracleStopIndex(overshoot, geo), 2u);
  // Never inside (4 m at best): the STOP / last index.
  EXPECT_EQ(OracleStopIndex({{0, 0}, {2, 0}, {4, 0}, {6, 0}, {6, 0}}, geo), 4u);
  // Exactly 3 m is not inside.
  EXPECT_EQ(OracleStopIndex({{0, 0}, {7, 0}, {8, 0}, {9, 0}}, geo), 2u);
  // A start inside the radius ends the episode before any step.
  EXPECT_EQ(OracleStopIndex({{9, 0}, {5, 0}}, geo), 0u);
}

TEST(NavMetricsTest, MetricsWithEarlyStopAtOracleSuccess) {
  const EpisodeInput full = Episode({{0, 0}, {5, 0}, {9, 0}, {13, 0}, {13.5, 0}}, true);
  const EpisodeInput cut = TruncateAtOracleSuccess(full);
  ASSERT_EQ(cut.positions.size(), 3u);
  EXPECT_TRUE(cut.stop_called);
  const EpisodeMetrics m = ComputeEpisodeMetrics(cut);
  EXPECT_DOUBLE_EQ(m.navigation_error, 1.0);
  EXPECT_DOUBLE_EQ(m.success, 1.0);
  EXPECT_DOUBLE_EQ(m.trajectory_length, 9.0);
  EXPECT_DOUBLE_EQ(m.spl, 1.0);  // l = 10 > TL = 9
  EXPECT_EQ(m.steps_taken, 2u);

  // A timeout that never gets inside stays a timeout.
  const EpisodeInput miss = TruncateAtOracleSuccess(Episode({{0, 0}, {2, 0}, {4, 0}}, false));
  EXPECT_EQ(miss.positions.size(), 3u);
  EXPECT_FALSE(miss.stop_called);
}

TEST(NavMetricsTest, SummaryReportsUnweightedMeans) {
  MetricsSummary summary;
  EXPECT_EQ(summary.count(), 0u);
  EXPECT_TRUE(std::isnan(summary.Means().success));

  EpisodeMetrics a;
  a.navigation_error = 4;
  a.oracle_navigation_error = 4;
  a.trajectory_length = 6;
  a.ndtw = 0.5;
  a.steps_taken = 4;
  EpisodeMetrics b;
  b.navigation_error = 2;
  b.oracle_navigation_error = 1;
  b.success = 1;
  b.oracle_success = 1;
  b.trajectory_length = 12;
  b.spl = 0.75;
  b.ndtw = 0.9;
  b.sdtw = 0.9;
  b.steps_taken = 7;
  EpisodeMetrics c = b;
  c.navigation_error = 0;
  c.spl = 0.25;
  c.ndtw = c.sdtw = 0.3;
  c.trajectory_length = 3;
  c.steps_taken = 1;
  summary.Add(a);
  summary.Add(b);
  summary.Add(c);

  const MetricsMeans mean = summary.Means();
  EXPECT_EQ(mean.count, 3u);
  EXPECT_EQ(summary.count(), 3u);
  EXPECT_NEAR(mean.navigation_error, 2.0, kTol);
  EXPECT_NEAR(mean.oracle_navigation_error, 2.0, kTol);
  EXPECT_NEAR(mean.success, 2.0 / 3.0, kTol);
  EXPECT_NEAR(mean.oracle_success, 2.0 / 3.0, kTol);
  EXPECT_NEAR(mean.trajectory_length, 7.0, kTol);
  EXPECT_NEAR(mean.spl, 1.0 / 3.0, kTol);
  EXPECT_NEAR(mean.ndtw, 1.7 / 3.0, kTol);
  EXPECT_NEAR(mean.sdtw, 0.4, kTol);
  EXPECT_NEAR(mean.steps_taken, 4.0, kTol);
}

TEST(NavMetricsTest, RejectsBadInput) {
  EpisodeInput e = Episode({}, true);
  EXPECT_THROW(ComputeEpisodeMetrics(e), std::invalid_argument);
  EXPECT_THROW(OracleStopIndex({}, EuclideanTo({0, 0})), std::invalid_argument);

  e = Episode({{0, 0}}, true);
  e.reference_path.clear();
  EXPECT_THROW(ComputeEpisodeMetrics(e), std::invalid_argument);

  e = Episode({{0, 0}}, true);
  e.geodesic = nullptr;
  EXPECT_THROW(ComputeEpisodeMetrics(e), std::invalid_argument);

  e = Episode({{0, 0}}, true);
  EXPECT_THROW(ComputeEpisodeMetrics(e, {.success_distance = 0}), std::invalid_argument);

  e.geodesic = [](Vec2) { return std::nan(""); };
  EXPECT_THROW(ComputeEpisodeMetrics(e), std::invalid_argument);

  EXPECT_THROW(DtwDistance({}, {{0, 0}}), std::invalid_argument);
  EXPECT_THROW(DtwDistance({{0, 0}}, {}), std::invalid_argument);

  // The message says what is wrong.
  try {
    ComputeEpisodeMetrics(Episode({}, true));
    FAIL();
  } catch (const std::invalid_argument& err) {
    EXPECT_NE(std::string(err.what()).find("empty position list"), std::string::npos);
  }
}

}  // namespace
}  // namespace anyact::sim::nav
