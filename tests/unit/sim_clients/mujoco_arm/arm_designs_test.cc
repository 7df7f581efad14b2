// What each arm's camera shows: every object a task's goal names (the object moved, the object or
// fixture part it goes on or into, the drawer, the stove) has pixels of its own in the first frame
// of every task of every suite, on every arm. A fixture in front of a bowl hides the task from
// the policy, which then learns the layout instead of looking.

#include <algorithm>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <gtest/gtest.h>

#include "sim_clients/mujoco_arm/arm_design.h"
#include "sim_clients/mujoco_arm/arm_scene.h"
#include "sim_clients/mujoco_arm/offscreen_renderer.h"
#include "sim_clients/mujoco_arm/scene_xml.h"
#include "sim_clients/mujoco_arm/suites.h"

namespace anyact::sim::arm {
namespace {

// At 128 px a bowl across the table covers about 40 pixels; 5 is still a patch of one 64 px
// policy frame's pixel or more.
constexpr int kMinPixels = 5;
// Evaluation state 0 of each task; a scene costs about 0.15 s to build, 160 of them per run.
constexpr int kStatesChecked = 1;

// The body whose subtree stands for a goal's name: the object itself, the drawer that a drawer
// atom names (its joint `<drawer>_slide`), the stove whose knob an atom names, or the body that
// carries a region site (a drawer, the basket, the stove's cook region). World sites (table
// regions) count as always visible: the table fills the view.
int GoalBody(const ArmScene& scene, const Predicate& p, const std::string& name) {
  const mjModel* m = scene.robot().model();
  if (scene.IsObject(name)) return scene.Body(name);
  if (p.kind == Predicate::kOpen || p.kind == Predicate::kClose)
    return m->jnt_bodyid[scene.Joint(name + "_slide")];
  return m->site_bodyid[scene.Site(name)];
}

bool InSubtree(const mjModel* m, int body, int root) {
  for (; body > 0; body = m->body_parentid[body])
    if (body == root) return true;
  return false;
}

// The bodies a goal names, each once: both sides of On and In, the drawer or stove of the others.
std::map<int, std::string> GoalBodies(const ArmScene& scene) {
  std::map<int, std::string> bodies;
  for (const Predicate& p : scene.task().goal) {
    for (const std::string& n : {p.a, p.b})
      if (!n.empty()) bodies.emplace(GoalBody(scene, p, n), n);
  }
  bodies.erase(0);
  return bodies;
}

// Known, and left for the next training of the shipped models, whose arm7 frames they change:
// arm7's camera faces the robot over the cabinet, whose drawers open towards the robot. So it sees
// the cabinet's back (not the drawer fronts), and the cabinet hides the bowl next to the cookie
// box. Each must stay hidden in every state checked: when fixed, this list must shrink.
const std::set<std::string> kKnownHidden = {
    "arm7 spatial task 6: akita_black_bowl_1",
    "arm7 goal task 0: wooden_cabinet_1_middle",
};

class ArmDesignsTest : public testing::TestWithParam<std::string> {};

TEST_P(ArmDesignsTest, EveryGoalObjectIsVisibleInTheFirstFrame) {
  const ArmDesign& design = ArmDesignByName(GetParam());
  std::vector<std::string> hidden;
  std::map<std::string, int> known_hidden;  // states in which each known case was hidden
  int checked = 0;
  for (const std::string& suite : SuiteNames()) {
    for (const TaskSpec& task : Suite(suite)) {
      ArmScene scene(design, task);
      const mjModel* m = scene.robot().model();
      OffscreenRenderer renderer(m, {128, 128, false});
      for (int state = 0; state < kStatesChecked; ++state) {
        scene.Reset(state);
        std::vector<int> ids;
        renderer.RenderGeomIds(m, scene.robot().data(), design.camera, &ids);
        for (const auto& [body, name] : GoalBodies(scene)) {
          const int pixels = static_cast<int>(std::count_if(ids.begin(), ids.end(), [&](int g) {
            return g >= 0 && InSubtree(m, m->geom_bodyid[g], body);
          }));
          ++checked;
          if (pixels >= kMinPixels) continue;
          const std::string what =
              fmt::format("{} {} task {}: {}", design.name, suite, task.id, name);
          if (kKnownHidden.contains(what))
            ++known_hidden[what];
          else
            hidden.push_back(fmt::format("{} (state {}, {} px)", what, state, pixels));
        }
      }
    }
  }
  EXPECT_GT(checked, 4 * 10 * kStatesChecked) << "fewer goal objects than tasks";
  EXPECT_TRUE(hidden.empty()) << hidden.size() << " of " << checked << " goal objects hidden:\n  "
                              << fmt::format("{}", fmt::join(hidden, "\n  "));
  for (const std::string& what : kKnownHidden) {
    if (!what.starts_with(design.name + " ")) continue;
    EXPECT_EQ(known_hidden[what], kStatesChecked)
        << what << " is visible now: take it off the list";
  }
}

// The camera on the hand looks past the fingers, as LIBERO's eye-in-hand: both fingers show in the
// lower half of its image, whatever arm carries the hand.
TEST_P(ArmDesignsTest, TheWristCameraSeesBothFingers) {
  ArmScene scene(ArmDesignByName(GetParam()), Task("spatial", 0));
  scene.Reset(0);
  const mjModel* m = scene.robot().model();
  OffscreenRenderer renderer(m, {64, 64, false});
  std::vector<int> ids;
  renderer.RenderGeomIds(m, scene.robot().data(), kWristCamera, &ids);
  for (const char* finger : {"finger_left", "finger_right"}) {
    const int body = mj_name2id(m, mjOBJ_BODY, finger);
    int lower = 0, upper = 0;
    for (size_t i = 0; i < ids.size(); ++i) {
      if (ids[i] < 0 || m->geom_bodyid[ids[i]] != body) continue;
      (i / 64 >= 32 ? lower : upper)++;
    }
    EXPECT_GT(lower, 20) << finger;
    EXPECT_EQ(upper, 0) << finger;
  }
}

INSTANTIATE_TEST_SUITE_P(EveryArm, ArmDesignsTest, testing::Values("arm7", "arm6", "arm5", "hand"));

TEST(ArmDesignsListTest, TheVisibilityTestCoversEveryArm) {
  std::set<std::string> names;
  for (const ArmDesign& d : ArmDesigns()) names.insert(d.name);
  EXPECT_EQ(names, (std::set<std::string>{"arm7", "arm6", "arm5", "hand"}));
}

}  // namespace
}  // namespace anyact::sim::arm
