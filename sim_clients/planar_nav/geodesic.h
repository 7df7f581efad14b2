#pragma once
// Geodesic (shortest walkable) distances in a floor plan, exact for the agent's disc: a
// visibility graph over the corners of every obstacle grown by the agent's radius and a margin,
// searched from the goal with Dijkstra. Distances are Euclidean along the shortest path around
// walls and furniture, as the navmesh geodesic VLN-CE uses; unreachable points are +infinity.

#include <limits>
#include <vector>

#include "sim_clients/planar_nav/floor_plan.h"
#include "sim_clients/planar_nav/geometry.h"

namespace anyact::sim::nav {

inline constexpr double kUnreachable = std::numeric_limits<double>::infinity();

// Metrics use margin 0 (the agent's disc exactly, as habitat's navmesh); the expert plans with
// ExpertGeodesicParams() so that its path keeps clear of corners.
struct GeodesicParams {
  double agent_radius = 0.1;  // metres
  double wall_half_thickness = 0.05;
  double margin = 0.0;  // extra clearance beyond the agent's radius
};

inline GeodesicParams ExpertGeodesicParams() {
  GeodesicParams p;
  p.margin = 0.05;
  return p;
}

// The obstacles of a plan as grown rectangles, and the visibility graph over their corners.
class NavGraph {
 public:
  explicit NavGraph(const FloorPlan& plan, const GeodesicParams& params = {});
  // True when the straight segment a-b stays out of every grown obstacle (an obstacle that
  // contains a or b does not count, so points that graze one still connect).
  bool Visible(Vec2 a, Vec2 b) const;
  // The nearest point to p outside every grown obstacle (p itself when it is outside): the agent
  // may stand closer to a wall than the margin, and must not see through that wall from there.
  Vec2 PushOut(Vec2 p) const;
  const std::vector<Vec2>& nodes() const { return nodes_; }
  const std::vector<Rect>& obstacles() const { return obstacles_; }
  const FloorPlan& plan() const { return plan_; }

 private:
  friend class GeodesicField;
  FloorPlan plan_;
  std::vector<Rect> obstacles_;
  std::vector<Vec2> nodes_;
  std::vector<std::vector<std::pair<int, double>>> edges_;
};

// Distances to one goal from anywhere.
class GeodesicField {
 public:
  GeodesicField(const NavGraph& graph, Vec2 goal);
  double DistanceFrom(Vec2 p) const;
  // The shortest path from p to the goal as a polyline (p first, goal last); empty if none.
  std::vector<Vec2> PathFrom(Vec2 p) const;
  Vec2 goal() const { return goal_; }

 private:
  // Where a path from a point joins the graph: the point itself, or the nearest one outside the
  // grown obstacles; node -1 means straight to the goal.
  struct Entry {
    Vec2 point;
    int node = -1;
    double cost = kUnreachable;
  };
  Entry EntryFrom(Vec2 p) const;
  Entry Enter(Vec2 from) const;
  const NavGraph& graph_;
  Vec2 goal_;
  std::vector<double> to_goal_;  // per node
  std::vector<int> next_;        // per node: the next node towards the goal, -1 for the goal
};

}  // namespace anyact::sim::nav
