#pragma once
// VLN-CE navigation metrics (habitat-lab v0.1.7 / VLN-CE measures, code-exact): navigation
// error, success, oracle success, trajectory length, SPL, nDTW and SDTW for one episode, and
// their unweighted means over many episodes.

#include <cstddef>
#include <functional>
#include <vector>

#include "sim_clients/planar_nav/geometry.h"

namespace anyact::sim::nav {

// d_geo(p, g): the geodesic distance from p to the episode's goal. The simulator closes over the
// goal, so the goal itself is not a separate input (one source of truth). Return +infinity for
// an unreachable point, never NaN.
using GeodesicFn = std::function<double(Vec2)>;

struct MetricsParams {
  // VLN-CE's SUCCESS_DISTANCE, used by success, oracle success and the nDTW normaliser.
  double success_distance = 3.0;
};

struct EpisodeInput {
  // p_0..p_T: the start, then one position after every step, including STOP's step (which
  // repeats the last position since STOP does not move).
  std::vector<Vec2> positions;
  bool stop_called = false;
  GeodesicFn geodesic;
  // The expert's dense path (VLN-CE's gt "locations"), N >= 1 points.
  std::vector<Vec2> reference_path;
};

struct EpisodeMetrics {
  double navigation_error = 0;         // NE = d_geo(p_T, g)
  double oracle_navigation_error = 0;  // min_t d_geo(p_t, g)
  double success = 0;                  // SR: STOP called and NE < d_th
  double oracle_success = 0;           // OSR: oracle NE < d_th
  double trajectory_length = 0;        // TL: Euclidean length of p_0..p_T
  double spl = 0;                      // SR * l / max(l, TL), l = d_geo(p_0, g)
  double ndtw = 0;                     // exp(-DTW(Q, R) / (|R| * d_th))
  double sdtw = 0;                     // SR * nDTW
  size_t steps_taken = 0;              // T
};

// All metrics of one episode. Throws std::invalid_argument for empty positions, an empty
// reference path, a missing geodesic function, a non-positive success distance or a NaN
// geodesic distance.
EpisodeMetrics ComputeEpisodeMetrics(const EpisodeInput& episode, const MetricsParams& params = {});

// UniVLA's protocol also ends an episode at the first step where oracle success is reached. This
// returns the index at which the episode would have ended under it: the first t in [0, T] with
// d_geo(p_t, g) < d_th, else T (the STOP step or the last step before timeout). Metrics computed
// on positions truncated there are "with early stop at oracle success" and must be reported
// separately from the standard VLN-CE numbers, never mixed with them.
size_t OracleStopIndex(const std::vector<Vec2>& positions, const GeodesicFn& geodesic,
                       const MetricsParams& params = {});

// The episode as it would have ended under that protocol: positions cut after OracleStopIndex,
// and stop_called set when the cut lands on an oracle hit (the protocol stops there).
EpisodeInput TruncateAtOracleSuccess(const EpisodeInput& episode, const MetricsParams& params = {});

// Q in nDTW: the positions with consecutive exact duplicates removed (VLN-CE skips a position
// equal to the last one recorded, so STOP's step and blocked moves do not count).
std::vector<Vec2> RemoveConsecutiveDuplicates(const std::vector<Vec2>& path);

// Exact dynamic-time-warping cost with Euclidean point distance. Throws std::invalid_argument on
// an empty input.
double DtwDistance(const std::vector<Vec2>& a, const std::vector<Vec2>& b);

// The unweighted means of per-episode metrics.
struct MetricsMeans {
  double navigation_error = 0;
  double oracle_navigation_error = 0;
  double success = 0;
  double oracle_success = 0;
  double trajectory_length = 0;
  double spl = 0;
  double ndtw = 0;
  double sdtw = 0;
  double steps_taken = 0;
  size_t count = 0;
};

class MetricsSummary {
 public:
  void Add(const EpisodeMetrics& m);
  size_t count() const { return count_; }
  // With no episodes every mean is NaN: there is nothing to average, and 0 would read as a score.
  MetricsMeans Means() const;

 private:
  MetricsMeans sums_;
  size_t count_ = 0;
};

}  // namespace anyact::sim::nav
