// The "last named object" diagnostic: which furniture an instruction names last, and where that
// sends the agent.

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "sim_clients/planar_nav/evaluate.h"
#include "sim_clients/planar_nav/geodesic.h"

namespace anyact::sim::nav {
namespace {

// A house with at least one furniture type that occurs once, and a second type.
struct Fixture {
  FloorPlan plan;
  std::string unique, other;
};

Fixture HouseWithAUniqueThing() {
  for (uint64_t seed = 1; seed < 50; ++seed) {
    Fixture f{GenerateFloorPlan(seed), "", ""};
    std::map<std::string, int> count;
    for (const Furniture& t : f.plan.furniture) ++count[t.name];
    for (const auto& [name, n] : count) {
      if (n == 1 && f.unique.empty() && name != "bed")
        f.unique = name;
      else if (f.other.empty() && name != "bed")
        f.other = name;
    }
    if (!f.unique.empty() && !f.other.empty()) return f;
  }
  ADD_FAILURE() << "no house with a unique furniture type in seeds 1..49";
  return {};
}

const Furniture& Only(const FloorPlan& plan, const std::string& name) {
  for (const Furniture& f : plan.furniture)
    if (f.name == name) return f;
  throw std::runtime_error("no " + name);
}

TEST(LastNamedObjectTest, GoesNextToTheFurnitureNamedLast) {
  const Fixture h = HouseWithAUniqueThing();
  const NavGraph graph(h.plan);
  const Vec2 start = graph.PushOut(h.plan.rooms[0].bounds.Center());
  const Furniture& target = Only(h.plan, h.unique);
  const std::string text =
      "Walk past the " + h.other + ", then go to the " + h.unique + " and stop.";
  const std::optional<Vec2> p = LastNamedObject(graph, text, start);
  ASSERT_TRUE(p.has_value()) << text;
  // Next to it: within its half-diagonal plus the agent's clearance.
  const double reach = std::hypot(target.half_size.x, target.half_size.y) + 0.5;
  EXPECT_LT(Distance(*p, target.center), reach) << text;
  // Named first instead, it is not the target.
  const std::optional<Vec2> q =
      LastNamedObject(graph, "Go to the " + h.unique + ", then past the " + h.other + ".", start);
  ASSERT_TRUE(q.has_value());
  EXPECT_GT(Distance(*q, target.center), 1e-6);
}

TEST(LastNamedObjectTest, ReadsSynonymsWholeWordsAndNothing) {
  const Fixture h = HouseWithAUniqueThing();
  const NavGraph graph(h.plan);
  const Vec2 start = graph.PushOut(h.plan.rooms[0].bounds.Center());
  EXPECT_FALSE(LastNamedObject(graph, "Walk down the hallway and stop.", start).has_value());
  // Part of a word is not the word: "bedroom" names no bed, "sinking" no sink.
  EXPECT_FALSE(LastNamedObject(graph, "Walk on, the bedroom floor is sinking.", start).has_value());
  for (uint64_t seed = 1; seed < 50; ++seed) {
    const FloorPlan plan = GenerateFloorPlan(seed);
    if (std::none_of(plan.furniture.begin(), plan.furniture.end(),
                     [](const Furniture& f) { return f.name == "fridge"; }))
      continue;
    const NavGraph g(plan);
    const Vec2 from = g.PushOut(plan.rooms[0].bounds.Center());
    const std::optional<Vec2> p = LastNamedObject(g, "Stop at the Refrigerator.", from);
    ASSERT_TRUE(p.has_value()) << "a synonym of fridge, any case";
    EXPECT_EQ(*p, *LastNamedObject(g, "Stop at the fridge.", from));
    return;
  }
  ADD_FAILURE() << "no house with a fridge in seeds 1..49";
}

}  // namespace
}  // namespace anyact::sim::nav
