#pragma once
// The shortest-path expert for a velocity-commanded base in the navigation houses: the discrete
// expert's plan and sight target (expert.h), steered by pursuit instead of 15-degree turns. It
// turns at a rate proportional to its heading error, slows as the error grows (turning in place
// past `turn_in_place`), eases in to the goal, and stops within `stop_distance` of it.
// Privileged: it reads the true pose and map. Deterministic.
//
//   PursuitExpert expert;
//   expert.Start(house, goal);
//   const VelocityCommand c = expert.Next(house.world);
//   house.world.Drive(c.linear, c.angular, 0.2);

#include <memory>
#include <vector>

#include "sim_clients/planar_nav/geodesic.h"
#include "sim_clients/planar_nav/house.h"

namespace anyact::sim::nav {

struct PursuitParams {
  double max_linear = 0.6;        // m/s
  double max_angular = 1.5;       // rad/s
  double heading_gain = 2.5;      // rad/s of turn per rad of heading error
  double turn_in_place = 1.0;     // rad of heading error beyond which it does not advance
  double step_seconds = 0.2;      // one control period (5 Hz), for easing in to the goal
  double stop_distance = 0.2;     // metres: stop once the goal is this close
  double waypoint_reached = 0.2;  // metres: then head for the next corner
  double lookahead = 2.0;         // metres of path ahead it may head for
  double sight_margin = 0.05;     // metres beyond the agent's radius the straight line must keep
  int stuck_steps = 5;            // blocked moves in a row before re-planning
};

struct VelocityCommand {
  double linear = 0;   // m/s
  double angular = 0;  // rad/s, counter-clockwise
  bool stop = false;   // the goal is reached: end the episode
};

class PursuitExpert {
 public:
  explicit PursuitExpert(const PursuitParams& params = {}) : params_(params) {}
  // Plans from the world's pose to `goal` on the house's expert graph.
  void Start(const House& house, Vec2 goal);
  // The command for the world's current pose. `blocked`: the last move fell short (re-plans
  // after stuck_steps of them).
  VelocityCommand Next(const World& world, bool blocked = false);

 private:
  PursuitParams params_;
  std::unique_ptr<GeodesicField> field_;
  std::vector<Vec2> plan_;
  size_t next_ = 1;
  int stuck_ = 0;
};

}  // namespace anyact::sim::nav
