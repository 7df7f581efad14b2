#pragma once
// A house ready to run episodes in: its plan, the physics world, and the two visibility graphs
// (exact for distances and metrics, with a margin for the expert's plan). Built once per seed.

#include <cstdint>

#include "sim_clients/planar_nav/floor_plan.h"
#include "sim_clients/planar_nav/geodesic.h"
#include "sim_clients/planar_nav/world.h"

namespace anyact::sim::nav {

struct House {
  explicit House(uint64_t seed)
      : plan(GenerateFloorPlan(seed)),
        world(plan),
        graph(plan),
        expert_graph(plan, ExpertGeodesicParams()) {}
  FloorPlan plan;
  World world;
  NavGraph graph;         // for distances and metrics
  NavGraph expert_graph;  // for the expert's plan
};

}  // namespace anyact::sim::nav
