#include "sim_clients/planar_nav/expert.h"

#include <cmath>
#include <numbers>

namespace anyact::sim::nav {

Action ActionTowards(const Pose& pose, Vec2 target, const WorldParams& world) {
  const Vec2 delta = target - pose.position;
  const double heading = std::atan2(delta.y, delta.x);
  const double error = std::remainder(heading - pose.yaw, 2 * std::numbers::pi);
  const double half_turn = world.turn_angle * std::numbers::pi / 360.0;
  if (error > half_turn) return Action::kTurnLeft;
  if (error < -half_turn) return Action::kTurnRight;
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
      a = ActionTowards(pose, plan[next], world->params());
    }
    const bool blocked = world->Step(a);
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

}  // namespace anyact::sim::nav
