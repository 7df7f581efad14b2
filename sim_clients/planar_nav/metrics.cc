#include "sim_clients/planar_nav/metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace anyact::sim::nav {
namespace {

void ValidateCommon(const std::vector<Vec2>& positions, const GeodesicFn& geodesic,
                    const MetricsParams& params) {
  if (positions.empty()) {
    throw std::invalid_argument("nav metrics: empty position list (need at least the start)");
  }
  if (!geodesic) throw std::invalid_argument("nav metrics: no geodesic distance function");
  if (!(params.success_distance > 0)) {
    throw std::invalid_argument("nav metrics: success_distance must be > 0, got " +
                                std::to_string(params.success_distance));
  }
}

// d_geo(p_t, g) for every t, each evaluated once (the simulator's path query is not free).
std::vector<double> GeodesicDistances(const std::vector<Vec2>& positions,
                                      const GeodesicFn& geodesic) {
  std::vector<double> d;
  d.reserve(positions.size());
  for (size_t t = 0; t < positions.size(); ++t) {
    const double v = geodesic(positions[t]);
    // NaN compares false everywhere and would silently count as "not within the radius".
    if (std::isnan(v)) {
      throw std::invalid_argument("nav metrics: geodesic distance is NaN at step " +
                                  std::to_string(t));
    }
    d.push_back(v);
  }
  return d;
}

}  // namespace

std::vector<Vec2> RemoveConsecutiveDuplicates(const std::vector<Vec2>& path) {
  std::vector<Vec2> q;
  q.reserve(path.size());
  for (const Vec2& p : path) {
    // Exact equality, as VLN-CE compares position lists with ==.
    if (q.empty() || p.x != q.back().x || p.y != q.back().y) q.push_back(p);
  }
  return q;
}

double DtwDistance(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  if (a.empty() || b.empty()) throw std::invalid_argument("DtwDistance: empty path");
  // Two rolling rows of D; D[-1][*] and D[*][-1] are +inf except D[-1][-1] = 0.
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> prev(b.size() + 1, kInf);
  std::vector<double> cur(b.size() + 1, kInf);
  prev[0] = 0;
  for (const Vec2& p : a) {
    cur[0] = kInf;
    for (size_t j = 0; j < b.size(); ++j) {
      cur[j + 1] = Distance(p, b[j]) + std::min({prev[j + 1], cur[j], prev[j]});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

EpisodeMetrics ComputeEpisodeMetrics(const EpisodeInput& episode, const MetricsParams& params) {
  ValidateCommon(episode.positions, episode.geodesic, params);
  if (episode.reference_path.empty()) {
    throw std::invalid_argument("nav metrics: empty reference path (nDTW needs the expert path)");
  }
  const std::vector<Vec2>& p = episode.positions;
  const double d_th = params.success_distance;
  const std::vector<double> d = GeodesicDistances(p, episode.geodesic);

  EpisodeMetrics m;
  m.steps_taken = p.size() - 1;
  m.navigation_error = d.back();
  m.oracle_navigation_error = *std::min_element(d.begin(), d.end());
  // Strict <, as in habitat-lab's Success and VLN-CE's OracleSuccess.
  m.success = episode.stop_called && m.navigation_error < d_th ? 1.0 : 0.0;
  m.oracle_success = m.oracle_navigation_error < d_th ? 1.0 : 0.0;

  for (size_t t = 1; t < p.size(); ++t) m.trajectory_length += Distance(p[t - 1], p[t]);

  const double l = d.front();
  const double denom = std::max(l, m.trajectory_length);
  // habitat-lab would divide 0 by 0 for a start on the goal with no motion; call that optimal.
  m.spl = denom > 0 ? m.success * l / denom : m.success;

  // VLN-CE calls fastdtw, which returns the cost of some valid warping (>= the optimum) on long
  // paths; the exact cost here can give a marginally higher nDTW than published numbers.
  const double dtw = DtwDistance(RemoveConsecutiveDuplicates(p), episode.reference_path);
  m.ndtw = std::exp(-dtw / (static_cast<double>(episode.reference_path.size()) * d_th));
  m.sdtw = m.success * m.ndtw;
  return m;
}

size_t OracleStopIndex(const std::vector<Vec2>& positions, const GeodesicFn& geodesic,
                       const MetricsParams& params) {
  ValidateCommon(positions, geodesic, params);
  const std::vector<double> d = GeodesicDistances(positions, geodesic);
  for (size_t t = 0; t < d.size(); ++t) {
    if (d[t] < params.success_distance) return t;
  }
  return positions.size() - 1;
}

EpisodeInput TruncateAtOracleSuccess(const EpisodeInput& episode, const MetricsParams& params) {
  const size_t end = OracleStopIndex(episode.positions, episode.geodesic, params);
  EpisodeInput out = episode;
  out.positions.resize(end + 1);
  // OracleStopIndex returns the last index also when nothing was reached; only a hit stops.
  if (episode.geodesic(episode.positions[end]) < params.success_distance) out.stop_called = true;
  return out;
}

void MetricsSummary::Add(const EpisodeMetrics& m) {
  sums_.navigation_error += m.navigation_error;
  sums_.oracle_navigation_error += m.oracle_navigation_error;
  sums_.success += m.success;
  sums_.oracle_success += m.oracle_success;
  sums_.trajectory_length += m.trajectory_length;
  sums_.spl += m.spl;
  sums_.ndtw += m.ndtw;
  sums_.sdtw += m.sdtw;
  sums_.steps_taken += static_cast<double>(m.steps_taken);
  ++count_;
}

MetricsMeans MetricsSummary::Means() const {
  const double n =
      count_ > 0 ? static_cast<double>(count_) : std::numeric_limits<double>::quiet_NaN();
  MetricsMeans mean;
  mean.navigation_error = sums_.navigation_error / n;
  mean.oracle_navigation_error = sums_.oracle_navigation_error / n;
  mean.success = sums_.success / n;
  mean.oracle_success = sums_.oracle_success / n;
  mean.trajectory_length = sums_.trajectory_length / n;
  mean.spl = sums_.spl / n;
  mean.ndtw = sums_.ndtw / n;
  mean.sdtw = sums_.sdtw / n;
  mean.steps_taken = sums_.steps_taken / n;
  mean.count = count_;
  return mean;
}

}  // namespace anyact::sim::nav
