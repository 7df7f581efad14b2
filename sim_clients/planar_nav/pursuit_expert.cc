#include "sim_clients/planar_nav/pursuit_expert.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sim_clients/planar_nav/expert.h"

namespace anyact::sim::nav {

void PursuitExpert::Start(const House& house, Vec2 goal) {
  field_ = std::make_unique<GeodesicField>(house.expert_graph, goal);
  plan_ = field_->PathFrom(house.world.pose().position);
  next_ = 1;
  stuck_ = 0;
}

VelocityCommand PursuitExpert::Next(const World& world, bool blocked) {
  const Pose pose = world.pose();
  const double to_goal = Distance(pose.position, field_->goal());
  if (plan_.size() < 2 || to_goal <= params_.stop_distance) return {.stop = true};
  // Pushed off the plan by contacts: plan again from here.
  stuck_ = blocked ? stuck_ + 1 : 0;
  if (stuck_ >= params_.stuck_steps) {
    plan_ = field_->PathFrom(pose.position);
    next_ = 1;
    stuck_ = 0;
    if (plan_.size() < 2) return {.stop = true};
  }
  while (next_ + 1 < plan_.size() &&
         Distance(pose.position, plan_[next_]) < params_.waypoint_reached) {
    ++next_;
  }
  const size_t target =
      SightTarget(world, plan_, next_, pose.position, params_.lookahead, params_.sight_margin);
  const Vec2 delta = plan_[target] - pose.position;
  const double error =
      std::remainder(std::atan2(delta.y, delta.x) - pose.yaw, 2 * std::numbers::pi);
  VelocityCommand c;
  c.angular = std::clamp(params_.heading_gain * error, -params_.max_angular, params_.max_angular);
  const double ahead = std::max(0.0, 1.0 - std::abs(error) / params_.turn_in_place);
  // Never overshoot the goal within one period.
  const double ease = to_goal / params_.step_seconds;
  c.linear = std::min(params_.max_linear * ahead, ease);
  return c;
}

}  // namespace anyact::sim::nav
