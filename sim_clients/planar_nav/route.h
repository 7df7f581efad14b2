#pragma once
// What an instruction can say about a path: its turns, the rooms it enters, the landmarks it
// passes and where it stops, worked out once for all the phrasings of that path.

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "sim_clients/planar_nav/floor_plan.h"
#include "sim_clients/planar_nav/geometry.h"

namespace anyact::sim::nav::instruction {

constexpr double kDeg = std::numbers::pi / 180;
constexpr double kTurn = 30 * kDeg;   // a heading change above this is a turn
constexpr double kCornerMerge = 1.0;  // corners within this span are one turn (a doorway's jambs)
constexpr double kPassReach = 1.5;    // furniture whose centre is this close to the path is passed
constexpr double kStopReach = 2.5;    // the stop landmark is at most this far from the goal
constexpr double kAttach = 1.5;       // a turn this close to a doorway is "turn left into"

inline double Wrap(double a) { return std::remainder(a, 2 * std::numbers::pi); }

struct Mark {       // something along the path: a turn, or furniture or a hallway door beside it
  double s, angle;  // arc length; for a turn, the heading change (positive = left)
  int index;        // the furniture or door; -1 for a turn
  bool left, door;  // which side it is on; a door rather than furniture
  Vec2 at;
};
struct Visit {  // a room entered at arc length s
  int room;
  double s;
  Vec2 at;
  double before, after;  // heading changes just before and after the threshold
};

// What an instruction can say about a path, worked out once for all its phrasings.
struct Route {
  std::vector<Vec2> points;
  std::vector<double> arc, heading;  // arc length at each point, heading of each segment
  double length = 0, initial = 0, final_heading = 0;  // initial: relative to the start yaw
  std::vector<Mark> marks;                            // turns and landmarks, by arc length
  std::vector<Visit> visits;
  int stop = -1;  // the furniture to stop at; -1 describes the goal room instead

  Vec2 At(double s) const {
    size_t i = 1;
    while (i + 1 < points.size() && s > arc[i]) ++i;
    if (points.size() < 2) return points.front();
    const double t = std::clamp((s - arc[i - 1]) / (arc[i] - arc[i - 1]), 0.0, 1.0);
    return points[i - 1] + (points[i] - points[i - 1]) * t;
  }
  double Change(double s0, double s1) const {  // heading change over the corners in (s0, s1]
    double a = 0;
    for (size_t i = 1; i < heading.size(); ++i) {
      if (arc[i] > s0 && arc[i] <= s1) a += Wrap(heading[i] - heading[i - 1]);
    }
    return a;
  }
  // Marks landmark c (furniture or door) when the path passes within reach of it, away from its
  // ends (what is at the start or the goal is not passed).
  void Beside(const FloorPlan& plan, Vec2 c, int index, bool door, double reach) {
    Mark best{0, 0, index, false, door, c};
    double distance = reach;
    for (size_t i = 1; i < points.size(); ++i) {
      const Vec2 a = points[i - 1], ab = points[i] - a;
      const double t = std::clamp(Dot(c - a, ab) / Dot(ab, ab), 0.0, 1.0);
      if (Distance(c, a + ab * t) > distance) continue;
      distance = Distance(c, a + ab * t);
      best.s = arc[i - 1] + t * (arc[i] - arc[i - 1]);
      best.left = Cross(ab, c - a) > 0;
    }
    const bool in_hall = !door || plan.RoomAt(At(best.s)) == 0;  // doors are passed in the hall
    if (distance < reach && in_hall && best.s > 0.5 && best.s < length - (door ? 0.5 : 1)) {
      marks.push_back(best);
    }
  }
};

Route Analyse(const FloorPlan& plan, const std::vector<Vec2>& path, double start_yaw);

}  // namespace anyact::sim::nav::instruction
