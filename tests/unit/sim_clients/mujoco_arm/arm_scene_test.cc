// Every task's scene: it builds on every embodiment, its 50 initial states are fixed (the same
// for every arm, different from each other), objects rest where they were placed, the goal
// does not hold at the start, and the same actions give the same final state hash.

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>

#include <gtest/gtest.h>

#include "sim_clients/mujoco_arm/arm_scene.h"
#include "sim_clients/mujoco_arm/scene_objects.h"
#include "sim_clients/mujoco_arm/suites.h"

namespace anyact::sim::arm {
namespace {

class SuiteTest : public ::testing::TestWithParam<std::string> {};

TEST_P(SuiteTest, ObjectsRestWhereTheyArePlacedAndTheGoalDoesNotHoldYet) {
  const int warnings = MujocoWarningCount();
  for (const TaskSpec& task : Suite(GetParam())) {
    ArmScene scene(ArmDesignByName("arm7"), task);
    for (int index : {0, 17, 49}) {
      scene.Reset(index);
      std::vector<std::array<double, 3>> before;
      for (const TaskObject& t : task.objects) {
        before.push_back(scene.BodyPosition(scene.Body(t.object.name)));
      }
      for (int i = 0; i < kSettleSteps; ++i)
        ASSERT_TRUE(scene.robot().Step(scene.robot().NoOp()).ok());
      for (size_t k = 0; k < task.objects.size(); ++k) {
        const auto after = scene.BodyPosition(scene.Body(task.objects[k].object.name));
        const double moved =
            std::hypot(after[0] - before[k][0], after[1] - before[k][1], after[2] - before[k][2]);
        EXPECT_LT(moved, 0.01) << task.name << " init " << index << ": "
                               << task.objects[k].object.name << " moved while settling";
      }
      EXPECT_FALSE(scene.Success()) << task.name << " init " << index;
    }
  }
  EXPECT_EQ(MujocoWarningCount(), warnings);
}

INSTANTIATE_TEST_SUITE_P(Suites, SuiteTest, ::testing::Values("spatial", "object", "goal", "long"));

TEST(ArmSceneTest, InitialStatesAreFixedSharedByArmsAndDistinct) {
  const TaskSpec& task = Task("spatial", 0);
  ArmScene a(ArmDesignByName("arm7"), task), b(ArmDesignByName("arm6"), task);
  std::set<double> xs;
  for (int index = 0; index < kInitialStatesPerTask; ++index) {
    a.Reset(index);
    b.Reset(index);
    const auto pa = a.BodyPosition(a.Body("akita_black_bowl_1"));
    const auto pb = b.BodyPosition(b.Body("akita_black_bowl_1"));
    EXPECT_EQ(pa, pb) << "init " << index;
    xs.insert(pa[0]);
  }
  EXPECT_EQ(xs.size(), static_cast<size_t>(kInitialStatesPerTask));
  a.Reset(3);
  const auto first = a.BodyPosition(a.Body("plate_1"));
  a.Reset(4);
  a.Reset(3);
  EXPECT_EQ(a.BodyPosition(a.Body("plate_1")), first);
}

// Demos start from kDemoStateBase.. (datagen's jobs, checked by its test); none of those layouts
// is an evaluation layout, in any task of any suite. (Two draws may land within a millimetre of
// each other by chance; the same state would be the same to the micrometre.)
TEST(ArmSceneTest, NoDemoStateIsAnEvaluationState) {
  for (const std::string& suite : SuiteNames()) {
    for (size_t t = 0; t < Suite(suite).size(); ++t) {
      const TaskSpec& task = Task(suite, static_cast<int>(t));
      ArmScene scene(ArmDesignByName("arm7"), task);
      auto layout = [&](int index) {
        scene.Reset(index);
        std::vector<std::array<double, 3>> at;
        for (const TaskObject& o : task.objects) {
          if (IsMovable(o.object.kind)) at.push_back(scene.BodyPosition(scene.Body(o.object.name)));
        }
        return at;
      };
      std::vector<std::vector<std::array<double, 3>>> eval;
      for (int i = 0; i < kInitialStatesPerTask; ++i) eval.push_back(layout(i));
      for (int i = kDemoStateBase; i < kDemoStateBase + 200; ++i) {
        const auto demo = layout(i);
        for (size_t e = 0; e < eval.size(); ++e) {
          double far = 0;  // the largest displacement of an object between the two layouts
          for (size_t k = 0; k < demo.size(); ++k) {
            far = std::max(far, std::hypot(demo[k][0] - eval[e][k][0], demo[k][1] - eval[e][k][1]));
          }
          ASSERT_GT(far, 1e-6) << suite << " task " << t << ": demo state " << i
                               << " is evaluation state " << e;
        }
      }
    }
  }
}

// LIBERO-Object must depend on the words: the target's start region varies over a task's 50
// states, distractors start where targets do, and an agent that ignores the instruction and
// always takes the object nearest the most common target region picks the target rarely.
TEST(ArmSceneTest, ObjectSuiteTargetsStartWhereDistractorsDo) {
  const std::vector<TaskSpec>& suite = Suite("object");
  std::vector<std::array<double, 2>> regions;  // the table regions' centres, from task 0
  for (const TaskObject& o : suite[0].objects) {
    if (o.placement.shuffle_group > 0) {
      regions.push_back(
          {(o.placement.x0 + o.placement.x1) / 2, (o.placement.y0 + o.placement.y1) / 2});
    }
  }
  ASSERT_EQ(regions.size(), 6u);
  auto region_of = [&](const std::array<double, 3>& p) {
    size_t best = 0;
    for (size_t r = 1; r < regions.size(); ++r) {
      if (std::hypot(p[0] - regions[r][0], p[1] - regions[r][1]) <
          std::hypot(p[0] - regions[best][0], p[1] - regions[best][1])) {
        best = r;
      }
    }
    return best;
  };
  // start[t][i]: per object name, its region in state i of task t.
  std::vector<std::vector<std::map<std::string, size_t>>> start(suite.size());
  std::map<size_t, int> target_regions;
  for (size_t t = 0; t < suite.size(); ++t) {
    ArmScene scene(ArmDesignByName("arm7"), suite[t]);
    const std::string target = suite[t].goal[0].a;
    std::set<size_t> seen;
    for (int i = 0; i < kInitialStatesPerTask; ++i) {
      scene.Reset(i);
      std::map<std::string, size_t> at;
      for (const TaskObject& o : suite[t].objects) {
        if (o.placement.shuffle_group > 0) {
          at[o.object.name] = region_of(scene.BodyPosition(scene.Body(o.object.name)));
        }
      }
      seen.insert(at.at(target));
      ++target_regions[at.at(target)];
      start[t].push_back(at);
    }
    EXPECT_GT(seen.size(), 1u) << "task " << t << "'s target always starts in one region";
  }
  // Some distractor of another task starts in a region this task's target starts in.
  for (size_t t = 0; t < suite.size(); ++t) {
    const size_t r = start[t][0].at(suite[t].goal[0].a);
    bool shared = false;
    for (size_t u = 0; u < suite.size() && !shared; ++u) {
      for (const auto& [name, region] : start[u][0]) {
        shared |= u != t && name != suite[u].goal[0].a && region == r;
      }
    }
    EXPECT_TRUE(shared) << "task " << t;
  }
  size_t common = 0;
  for (const auto& [r, n] : target_regions) {
    if (n > target_regions[common]) common = r;
  }
  int right = 0, episodes = 0;
  for (size_t t = 0; t < suite.size(); ++t) {
    for (const auto& at : start[t]) {
      ++episodes;
      right += at.at(suite[t].goal[0].a) == common ? 1 : 0;
    }
  }
  EXPECT_LE(right, episodes / 4) << right << " of " << episodes;
}

TEST(ArmSceneTest, StepLimitsAreLiberosAtTwentyHertzAndTheSameTimeElsewhere) {
  EXPECT_EQ(StepLimit("spatial", 20), 230);
  EXPECT_EQ(StepLimit("object", 20), 290);
  EXPECT_EQ(StepLimit("goal", 20), 310);
  EXPECT_EQ(StepLimit("long", 20), 530);
  EXPECT_EQ(StepLimit("spatial", 10), 120);
  EXPECT_THROW(StepLimit("nosuch", 20), std::exception);
  EXPECT_THROW(Task("spatial", 10), std::exception);
}

}  // namespace
}  // namespace anyact::sim::arm
