#pragma once
// The shortest-path expert: follows the geodesic path planned from the start with VLN-CE's
// discrete actions (turn towards the next corner when off by more than half a turn, else
// forward), and STOPs when the goal is within reach. Privileged: it reads the true pose and map.
// It commits to its plan (re-planning only when stuck), so that it cannot dither between two
// nearly equal routes.

#include <vector>

#include "sim_clients/planar_nav/geodesic.h"
#include "sim_clients/planar_nav/world.h"

namespace anyact::sim::nav {

struct ExpertParams {
  double stop_distance = 0.2;     // metres: STOP once the goal is this close
  double waypoint_reached = 0.2;  // metres: then head for the next corner
  int max_steps = 500;            // VLN-CE's episode limit
  int stuck_steps = 3;            // forward moves without progress before re-planning
};

// The action that turns towards, or moves to, target.
Action ActionTowards(const Pose& pose, Vec2 target, const WorldParams& world);

struct Rollout {
  std::vector<Action> actions;  // ends with STOP unless the step limit came first
  std::vector<Vec2> positions;  // the start, then one per action
  bool stopped = false;
};

// Runs the expert from the world's current pose until STOP or the step limit.
Rollout RunExpert(World* world, const GeodesicField& field, const ExpertParams& params = {});

}  // namespace anyact::sim::nav
