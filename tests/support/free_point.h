#pragma once
// A random free spot of a navigation house for tests: inside a room, 0.4 m from its walls, with
// `clearance` around the agent's disc.

#include <random>

#include "sim_clients/planar_nav/world.h"

namespace anyact::sim::nav {

inline Vec2 FreePoint(const World& world, std::mt19937_64& rng, double clearance = 0.1) {
  const FloorPlan& plan = world.plan();
  for (;;) {
    const Room& r =
        plan.rooms[std::uniform_int_distribution<size_t>(0, plan.rooms.size() - 1)(rng)];
    const Vec2 p{
        std::uniform_real_distribution<double>(r.bounds.min.x + 0.4, r.bounds.max.x - 0.4)(rng),
        std::uniform_real_distribution<double>(r.bounds.min.y + 0.4, r.bounds.max.y - 0.4)(rng)};
    if (world.IsFree(p, clearance)) return p;
  }
}

}  // namespace anyact::sim::nav
