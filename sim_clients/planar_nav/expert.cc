#include "sim_clients/planar_nav/expert.h"

#include <cmath>
#include <numbers>

namespace anyact::sim::nav {

namespace {

// Whether the agent fits along the straight line from a to b with `margin` to spare.
bool InSight(const World& world, Vec2 a, Vec2 b, double margin) {
  const double length = Distance(a, b);
  const int samples = 1 + static_cast<int>(length / 0.05);
  for (int i = 1; i <= samples; ++i) {
    const double t = static_cast<double>(i) / samples;
    if (!world.IsFree(a + (b - a) * t, margin)) return false;
  }
  return true;
}

}  // namespace

size_t SightTarget(const World& world, const std::vector<Vec2>& plan, size_t next, Vec2 from,
                   double lookahead, double sight_margin) {
  size_t best = next;
  double along = Distance(from, plan[next]);
  for (size_t k = next + 1; k < plan.size(); ++k) {
    along += Distance(plan[k - 1], plan[k]);
    if (along > lookahead || !InSight(world, from, plan[k], sight_margin)) break;
    best = k;
  }
  return best;
}

Action ActionTowards(const Pose& pose, Vec2 target, const WorldParams& world,
                     double turn_threshold) {
  const Vec2 delta = target - pose.position;
  const double heading = std::atan2(delta.y, delta.x);
  const double error = std::remainder(heading - pose.yaw, 2 * std::numbers::pi);
  const double threshold = turn_threshold * world.turn_angle * std::numbers::pi / 180.0;
  if (error > threshold) return Action::kTurnLeft;
  if (error < -threshold) return Action::kTurnRight;
  return Action::kMoveForward;
}

Rollout RunExpert(World* world, const GeodesicField& field, const ExpertParams& params) {
  Rollout r;
  r.positions.push_back(world->pose().position);
  std::vector<Vec2> plan = field.PathFrom(world->pose().position);
  size_t next = 1;
  int stuck = 0;
  while (static_cast<int>(r.actions.size()) < params.max_steps) {
    const Pose pose = world->pose();
    while (next + 1 < plan.size() &&
           Distance(pose.position, plan[next]) < params.waypoint_reached) {
      ++next;
    }
    Action a = Action::kStop;
    if (plan.size() >= 2 && Distance(pose.position, field.goal()) > params.stop_distance) {
      const size_t target =
          SightTarget(*world, plan, next, pose.position, params.lookahead, params.sight_margin);
      a = ActionTowards(pose, plan[target], world->params(), params.turn_threshold);
    }
    const bool blocked = world->Step(a);
    r.blocked_forward += blocked && a == Action::kMoveForward ? 1 : 0;
    r.actions.push_back(a);
    r.positions.push_back(world->pose().position);
    if (a == Action::kStop) {
      r.stopped = true;
      break;
    }
    // Pushed off the plan by a contact: plan again from here.
    stuck = blocked ? stuck + 1 : 0;
    if (stuck >= params.stuck_steps) {
      plan = field.PathFrom(world->pose().position);
      next = 1;
      stuck = 0;
    }
  }
  return r;
}

void ActionMix::Add(const Rollout& r) {
  bool zigzag = false;
  for (size_t i = 0; i < r.actions.size(); ++i) {
    const Action a = r.actions[i];
    forward += a == Action::kMoveForward;
    left += a == Action::kTurnLeft;
    right += a == Action::kTurnRight;
    stop += a == Action::kStop;
    if (i + 2 < r.actions.size() && r.actions[i + 1] == Action::kMoveForward) {
      const Action c = r.actions[i + 2];
      zigzag |= (a == Action::kTurnLeft && c == Action::kTurnRight) ||
                (a == Action::kTurnRight && c == Action::kTurnLeft);
    }
  }
  blocked += r.blocked_forward;
  ++episodes;
  zigzag_episodes += zigzag;
  blocked_episodes += r.blocked_forward > 0;
}

}  // namespace anyact::sim::nav
