#include "sim_clients/planar_nav/geodesic.h"

#include <numbers>
#include <queue>

namespace anyact::sim::nav {
namespace {

constexpr double kCornerOffset = 1e-3;  // nodes sit just outside their obstacle

bool StrictlyInside(const Rect& r, Vec2 p) {
  return p.x > r.min.x && p.x < r.max.x && p.y > r.min.y && p.y < r.max.y;
}

// Liang-Barsky: does the segment a-b pass through the open interior of r?
bool CrossesInterior(const Rect& r, Vec2 a, Vec2 b) {
  double t0 = 0, t1 = 1;
  const Vec2 d = b - a;
  const double p[4] = {-d.x, d.x, -d.y, d.y};
  const double q[4] = {a.x - r.min.x, r.max.x - a.x, a.y - r.min.y, r.max.y - a.y};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0) {
      if (q[i] <= 0) return false;  // parallel and outside (or on) this slab's edge
      continue;
    }
    const double t = q[i] / p[i];
    if (p[i] < 0)
      t0 = std::max(t0, t);
    else
      t1 = std::min(t1, t);
    if (t0 >= t1) return false;
  }
  return t1 - t0 > 1e-9;
}

}  // namespace

NavGraph::NavGraph(const FloorPlan& plan, const GeodesicParams& params) : plan_(plan) {
  const double grow = params.agent_radius + params.margin;
  for (const Wall& w : plan_.walls) {
    const double t = params.wall_half_thickness + grow;
    obstacles_.push_back({{std::min(w.a.x, w.b.x) - t, std::min(w.a.y, w.b.y) - t},
                          {std::max(w.a.x, w.b.x) + t, std::max(w.a.y, w.b.y) + t}});
  }
  for (const Furniture& f : plan_.furniture) {
    obstacles_.push_back(
        {f.center - f.half_size - Vec2{grow, grow}, f.center + f.half_size + Vec2{grow, grow}});
  }
  // Corners that are free and inside the house are the graph's nodes.
  for (const Rect& r : obstacles_) {
    const double o = kCornerOffset;
    for (Vec2 c : {Vec2{r.min.x - o, r.min.y - o}, Vec2{r.max.x + o, r.min.y - o},
                   Vec2{r.min.x - o, r.max.y + o}, Vec2{r.max.x + o, r.max.y + o}}) {
      bool free = plan_.RoomAt(c) >= 0;
      for (const Rect& other : obstacles_) free &= !StrictlyInside(other, c);
      if (free) nodes_.push_back(c);
    }
  }
  edges_.resize(nodes_.size());
  for (size_t i = 0; i < nodes_.size(); ++i) {
    for (size_t j = i + 1; j < nodes_.size(); ++j) {
      if (!Visible(nodes_[i], nodes_[j])) continue;
      const double d = Distance(nodes_[i], nodes_[j]);
      edges_[i].push_back({static_cast<int>(j), d});
      edges_[j].push_back({static_cast<int>(i), d});
    }
  }
}

bool NavGraph::Visible(Vec2 a, Vec2 b) const {
  for (const Rect& r : obstacles_) {
    if (StrictlyInside(r, a) || StrictlyInside(r, b)) continue;
    if (CrossesInterior(r, a, b)) return false;
  }
  return true;
}

Vec2 NavGraph::PushOut(Vec2 p) const {
  for (int round = 0; round < 4; ++round) {
    bool moved = false;
    for (const Rect& r : obstacles_) {
      if (!StrictlyInside(r, p)) continue;
      // Leave through the nearest side.
      const double o = kCornerOffset;
      const double left = p.x - r.min.x, right = r.max.x - p.x;
      const double down = p.y - r.min.y, up = r.max.y - p.y;
      const double m = std::min({left, right, down, up});
      if (m == left)
        p.x = r.min.x - o;
      else if (m == right)
        p.x = r.max.x + o;
      else if (m == down)
        p.y = r.min.y - o;
      else
        p.y = r.max.y + o;
      moved = true;
    }
    if (!moved) break;
  }
  return p;
}

GeodesicField::GeodesicField(const NavGraph& graph, Vec2 goal)
    : graph_(graph),
      goal_(goal),
      to_goal_(graph.nodes_.size(), kUnreachable),
      next_(graph.nodes_.size(), -1) {
  // Dijkstra from the goal: nodes that see the goal start at their straight distance.
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  for (size_t i = 0; i < graph_.nodes_.size(); ++i) {
    if (graph_.Visible(graph_.nodes_[i], goal)) {
      to_goal_[i] = Distance(graph_.nodes_[i], goal);
      queue.push({to_goal_[i], static_cast<int>(i)});
    }
  }
  while (!queue.empty()) {
    const auto [d, i] = queue.top();
    queue.pop();
    if (d > to_goal_[i]) continue;
    for (const auto& [j, w] : graph_.edges_[i]) {
      if (d + w < to_goal_[j]) {
        to_goal_[j] = d + w;
        next_[j] = i;
        queue.push({to_goal_[j], j});
      }
    }
  }
}

GeodesicField::Entry GeodesicField::EntryFrom(Vec2 p) const {
  Entry e;
  if (graph_.Visible(p, goal_)) {
    e.cost = Distance(p, goal_);
    return e;
  }
  for (size_t i = 0; i < graph_.nodes_.size(); ++i) {
    const double via = Distance(p, graph_.nodes_[i]) + to_goal_[i];
    if (via < e.cost && graph_.Visible(p, graph_.nodes_[i])) {
      e.cost = via;
      e.node = static_cast<int>(i);
    }
  }
  return e;
}

GeodesicField::Entry GeodesicField::Enter(Vec2 from) const {
  Entry e = EntryFrom(graph_.PushOut(from));
  e.point = graph_.PushOut(from);
  e.cost += Distance(from, e.point);
  // Wedged where grown obstacles meet: step to the nearest nearby point that sees the graph.
  for (double r = 0.05; e.cost == kUnreachable && r <= 1.0; r += 0.05) {
    for (int k = 0; k < 16; ++k) {
      const Vec2 c = from + FromAngle(k * std::numbers::pi / 8) * r;
      if (graph_.plan().RoomAt(c) < 0 || !(graph_.PushOut(c) == c)) continue;
      Entry candidate = EntryFrom(c);
      candidate.point = c;
      candidate.cost += r;
      if (candidate.cost < e.cost) e = candidate;
    }
  }
  return e;
}

double GeodesicField::DistanceFrom(Vec2 from) const { return Enter(from).cost; }

std::vector<Vec2> GeodesicField::PathFrom(Vec2 from) const {
  const Entry e = Enter(from);
  if (e.cost == kUnreachable) return {};
  std::vector<Vec2> path{from};
  if (!(e.point == from)) path.push_back(e.point);
  for (int i = e.node; i >= 0; i = next_[i]) path.push_back(graph_.nodes_[i]);
  path.push_back(goal_);
  return path;
}

}  // namespace anyact::sim::nav
