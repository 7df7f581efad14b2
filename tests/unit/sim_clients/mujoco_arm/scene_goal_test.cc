// Every task's goal can hold: the goal state is scripted by hand (objects set down where the goal
// puts them, drawers and knobs set by their joints), physics settles it, and Success() must then
// be true; undoing any one atom must make it false again. A goal that can never hold (a drawer
// predicate on the wrong joint, a region no object can be in) fails here, not after a training.

#include <algorithm>
#include <map>
#include <set>

#include <gtest/gtest.h>

#include "sim_clients/mujoco_arm/arm_scene.h"
#include "sim_clients/mujoco_arm/scene_objects.h"
#include "sim_clients/mujoco_arm/suites.h"

namespace anyact::sim::arm {
namespace {

void SetJointPosition(ArmScene* scene, const std::string& joint, double q) {
  const mjModel* m = scene->robot().model();
  mjData* d = scene->robot().data();
  const int j = scene->Joint(joint);
  d->qpos[m->jnt_qposadr[j]] = q;
  d->qvel[m->jnt_dofadr[j]] = 0;
  mj_forward(m, d);
}

// Sets a movable object's free joint: at (x, y, z), upright, at rest.
void PlaceObject(ArmScene* scene, const std::string& name, double x, double y, double z) {
  const mjModel* m = scene->robot().model();
  mjData* d = scene->robot().data();
  const int j = scene->Joint(name);
  double* q = d->qpos + m->jnt_qposadr[j];
  q[0] = x, q[1] = y, q[2] = z, q[3] = 1, q[4] = q[5] = q[6] = 0;
  std::fill_n(d->qvel + m->jnt_dofadr[j], 6, 0.0);
  mj_forward(m, d);
}

bool IsJointAtom(const Predicate& p) { return p.kind >= Predicate::kOpen; }

// Where the goal puts `p.a`: on an object, on a region's surface, or inside a region's box;
// the `slot`-th of `slots` objects bound for the same region are set side by side along x.
void SetAtom(ArmScene* scene, const Predicate& p, int slot = 0, int slots = 1) {
  switch (p.kind) {
    case Predicate::kOpen:
      return SetJointPosition(scene, p.a + "_slide", -0.18);
    case Predicate::kClose:
      return SetJointPosition(scene, p.a + "_slide", 0.005);
    case Predicate::kTurnOn:
      return SetJointPosition(scene, p.a + "_knob", 1.0);
    case Predicate::kTurnOff:
      return SetJointPosition(scene, p.a + "_knob", -0.2);
    case Predicate::kOn:
    case Predicate::kIn:
      break;
  }
  const double half_a = scene->Object(p.a).half[2];
  if (scene->IsObject(p.b)) {
    const auto at = scene->BodyPosition(scene->Body(p.b));
    return PlaceObject(scene, p.a, at[0], at[1],
                       at[2] + scene->Object(p.b).half[2] + half_a + 0.01);
  }
  const auto at = scene->SitePosition(scene->Site(p.b));
  const auto size = scene->SiteSize(scene->Site(p.b));
  const double floor = p.kind == Predicate::kIn ? at[2] - size[2] : at[2];
  const double dx = -size[0] + (2 * slot + 1) * size[0] / slots;
  PlaceObject(scene, p.a, at[0] + dx, at[1], floor + half_a + 0.01);
}

// The opposite of an atom: the object lifted 15 cm clear, the joint at its other end.
void UndoAtom(ArmScene* scene, const Predicate& p) {
  switch (p.kind) {
    case Predicate::kOpen:
      return SetJointPosition(scene, p.a + "_slide", 0.005);
    case Predicate::kClose:
      return SetJointPosition(scene, p.a + "_slide", -0.18);
    case Predicate::kTurnOn:
      return SetJointPosition(scene, p.a + "_knob", -0.2);
    case Predicate::kTurnOff:
      return SetJointPosition(scene, p.a + "_knob", 1.0);
    case Predicate::kOn:
    case Predicate::kIn:
      break;
  }
  const auto at = scene->BodyPosition(scene->Body(p.a));
  PlaceObject(scene, p.a, at[0], at[1], at[2] + 0.15);
}

void Settle(ArmScene* scene, int steps) {
  for (int i = 0; i < steps; ++i) ASSERT_TRUE(scene->robot().Step(scene->robot().NoOp()).ok());
}

// Joints first (objects go into a drawer as it will stand), then objects under objects before
// the objects on them.
std::vector<Predicate> InPlacingOrder(std::vector<Predicate> goal) {
  std::vector<Predicate> out;
  std::set<std::string> placed;
  for (const Predicate& p : goal) {
    if (IsJointAtom(p)) out.push_back(p);
  }
  std::vector<Predicate> left;
  for (const Predicate& p : goal) {
    if (!IsJointAtom(p)) left.push_back(p);
  }
  while (!left.empty()) {
    const size_t before = left.size();
    for (auto it = left.begin(); it != left.end();) {
      const bool waits = std::any_of(
          left.begin(), left.end(), [&](const Predicate& q) { return &q != &*it && q.a == it->b; });
      if (waits) {
        ++it;
      } else {
        out.push_back(*it);
        it = left.erase(it);
      }
    }
    if (left.size() == before) break;  // a cycle: left for the test to report
  }
  return out;
}

class SceneGoalTest : public ::testing::TestWithParam<std::string> {};

TEST_P(SceneGoalTest, EveryTasksGoalHoldsWhenScriptedAndFailsWhenAnyAtomIsUndone) {
  std::set<Predicate::Kind> kinds_seen;
  for (const TaskSpec& task : Suite(GetParam())) {
    ArmScene scene(ArmDesignByName("arm7"), task);
    scene.Reset(0);
    Settle(&scene, kSettleSteps);
    ASSERT_FALSE(scene.Success()) << task.name << ": the goal holds before anything was done";
    const std::vector<Predicate> order = InPlacingOrder(task.goal);
    ASSERT_EQ(order.size(), task.goal.size()) << task.name << ": objects on each other in a cycle";
    std::map<std::string, int> slots, used;
    for (const Predicate& p : order) {
      if (!IsJointAtom(p) && !scene.IsObject(p.b)) ++slots[p.b];
    }
    for (const Predicate& p : order) {
      if (IsJointAtom(p) || scene.IsObject(p.b)) {
        SetAtom(&scene, p);
      } else {
        SetAtom(&scene, p, used[p.b]++, slots[p.b]);
      }
    }
    Settle(&scene, 20);  // one second at 20 Hz: set down, come to rest
    for (const Predicate& p : task.goal) {
      EXPECT_TRUE(scene.Holds(p)) << task.name << ": atom " << p.kind << "(" << p.a << ", " << p.b
                                  << ") does not hold in the scripted goal state";
      kinds_seen.insert(p.kind);
    }
    ASSERT_TRUE(scene.Success()) << task.name;
    // Each atom undone alone, from the settled goal state, must break the goal.
    const mjModel* m = scene.robot().model();
    mjData* d = scene.robot().data();
    const std::vector<double> qpos(d->qpos, d->qpos + m->nq), qvel(d->qvel, d->qvel + m->nv);
    for (const Predicate& p : task.goal) {
      std::copy(qpos.begin(), qpos.end(), d->qpos);
      std::copy(qvel.begin(), qvel.end(), d->qvel);
      mj_forward(m, d);
      ASSERT_TRUE(scene.Success()) << task.name << ": the goal state was not restored";
      UndoAtom(&scene, p);
      EXPECT_FALSE(scene.Success()) << task.name << ": atom " << p.kind << "(" << p.a << ", " << p.b
                                    << ") undone and the goal still holds";
    }
  }
  EXPECT_FALSE(kinds_seen.empty());
}

INSTANTIATE_TEST_SUITE_P(Suites, SceneGoalTest,
                         ::testing::Values("spatial", "object", "goal", "long"));

}  // namespace
}  // namespace anyact::sim::arm
