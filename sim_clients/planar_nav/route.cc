#include "sim_clients/planar_nav/route.h"

namespace anyact::sim::nav::instruction {

Route Analyse(const FloorPlan& plan, const std::vector<Vec2>& path, double start_yaw) {
  Route r;
  for (Vec2 p : path) {
    if (r.points.empty() || Distance(p, r.points.back()) > 1e-6) r.points.push_back(p);
  }
  r.arc.push_back(0);
  for (size_t i = 1; i < r.points.size(); ++i) {
    const Vec2 d = r.points[i] - r.points[i - 1];
    r.arc.push_back(r.arc.back() + Norm(d));
    r.heading.push_back(std::atan2(d.y, d.x));
  }
  r.length = r.arc.back();
  r.initial = r.heading.empty() ? 0 : Wrap(r.heading[0] - start_yaw);
  r.final_heading = r.heading.empty() ? start_yaw : r.heading.back();
  // Rooms every 0.25 m; a run under 0.5 m mid-path is a cut corner, not a visit.
  std::vector<std::pair<int, double>> runs;  // room, arc length where it starts
  std::vector<int> samples;
  const int n = std::max(1, static_cast<int>(std::ceil(r.length / 0.25)));
  for (int k = 0; k <= n; ++k) {
    const int room = plan.RoomAt(r.At(r.length * k / n));
    if (room >= 0 && !runs.empty() && runs.back().first == room) ++samples.back();
    if (room < 0 || (!runs.empty() && runs.back().first == room)) continue;
    runs.push_back({room, r.length * k / n});
    samples.push_back(1);
  }
  for (size_t k = 0; k < runs.size(); ++k) {
    if (k > 0 && k + 1 < runs.size() && samples[k] < 2) continue;
    if (!r.visits.empty() && r.visits.back().room == runs[k].first) continue;
    // The exact threshold, between the last sample outside and the first inside.
    double lo = std::max(runs[k].second - 0.25, 0.0), s = runs[k].second;
    for (int it = 0; k > 0 && it < 10; ++it) {
      (plan.RoomAt(r.At((lo + s) / 2)) == runs[k].first ? s : lo) = (lo + s) / 2;
    }
    r.visits.push_back(
        {runs[k].first, s, r.At(s), r.Change(s - kAttach, s), r.Change(s, s + kAttach)});
  }
  // Corners within a short span are one turn: a path rounds both jambs of a doorway. A turn at a
  // doorway belongs to the room change ("turn left into the hallway"), a sidestep in the first
  // metre to facing the way to go.
  for (size_t i = 1, j; i < r.heading.size(); i = j + 1) {
    double angle = Wrap(r.heading[i] - r.heading[i - 1]);
    for (j = i; j + 1 < r.heading.size() && r.arc[j + 1] - r.arc[i] < kCornerMerge; ++j) {
      angle += Wrap(r.heading[j + 1] - r.heading[j]);
    }
    const double s = (r.arc[i] + r.arc[j]) / 2;
    const bool at_door =
        std::any_of(r.visits.begin() + std::min<size_t>(1, r.visits.size()), r.visits.end(),
                    [&](const Visit& v) { return std::abs(v.s - s) < kAttach; });
    if (i == 1 && s < 0.75)
      r.initial = Wrap(r.initial + angle);
    else if (std::abs(angle) > kTurn && !at_door)
      r.marks.push_back({s, angle, -1, false, false, r.At(s)});
  }
  const Vec2 goal = r.points.back();
  double nearest = kStopReach;
  for (size_t f = 0; f < plan.furniture.size(); ++f) {
    const double d = Distance(plan.furniture[f].center, goal);
    if (plan.furniture[f].room == plan.RoomAt(goal) && d <= nearest) nearest = d, r.stop = f;
  }
  for (size_t f = 0; f < plan.furniture.size(); ++f) {
    if (static_cast<int>(f) != r.stop)
      r.Beside(plan, plan.furniture[f].center, f, false, kPassReach);
  }
  // Hallway doors of rooms the path does not enter ("pass the bathroom on your left").
  for (size_t d = 0; d < plan.doors.size(); ++d) {
    const Door& door = plan.doors[d];
    if (door.room_a == 0 && std::none_of(r.visits.begin(), r.visits.end(),
                                         [&](const Visit& v) { return v.room == door.room_b; })) {
      r.Beside(plan, door.center, d, true, plan.rooms[0].bounds.Height() + 0.3);
    }
  }
  std::stable_sort(r.marks.begin(), r.marks.end(),
                   [](const Mark& a, const Mark& b) { return a.s < b.s; });
  return r;
}

}  // namespace anyact::sim::nav::instruction
