#pragma once
// The shortest-path expert: follows the geodesic path planned from the start with VLN-CE's
// discrete actions, and STOPs when the goal is within reach. It heads for the farthest point of
// the path ahead that it sees with room to spare, and turns only when off by more than a turn
// step, so it neither zigzags nor grazes walls. Privileged: it reads the true pose and map.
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
  double lookahead = 2.0;         // metres of path ahead it may head for
  double sight_margin = 0.05;     // metres beyond the agent's radius the straight line must keep
  double turn_threshold = 1.0;    // turn steps of heading error before it turns
};

// The farthest point of `plan` from index `next` on, within `lookahead` metres along the path,
// that the agent at `from` sees with `sight_margin` to spare beyond its radius.
size_t SightTarget(const World& world, const std::vector<Vec2>& plan, size_t next, Vec2 from,
                   double lookahead, double sight_margin);

// The action that turns towards, or moves to, target: a turn once the heading error passes
// `turn_threshold` turn steps (0.5: the nearest heading a turn can reach).
Action ActionTowards(const Pose& pose, Vec2 target, const WorldParams& world,
                     double turn_threshold = 0.5);

struct Rollout {
  std::vector<Action> actions;  // ends with STOP unless the step limit came first
  std::vector<Vec2> positions;  // the start, then one per action
  bool stopped = false;
  int blocked_forward = 0;  // forward steps that a wall or furniture blocked or deflected
};

// How an agent's episodes move: the share of each action, of episodes with a zigzag (a turn,
// one forward step, the opposite turn) and of episodes with a blocked or deflected step.
struct ActionMix {
  long forward = 0, left = 0, right = 0, stop = 0, blocked = 0;
  int episodes = 0, zigzag_episodes = 0, blocked_episodes = 0;
  void Add(const Rollout& r);
  long actions() const { return forward + left + right + stop; }
};

// Runs the expert from the world's current pose until STOP or the step limit.
Rollout RunExpert(World* world, const GeodesicField& field, const ExpertParams& params = {});

}  // namespace anyact::sim::nav
