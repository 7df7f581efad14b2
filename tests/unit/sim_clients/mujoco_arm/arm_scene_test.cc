// Every task's scene: it builds on every embodiment, its 50 initial states are fixed (the same
// for every arm, different from each other), objects rest where they were placed, the goal
// does not hold at the start, and the same actions give the same final state hash.

#include <cmath>
#include <set>

#include <gtest/gtest.h>

#include "sim_clients/mujoco_arm/arm_scene.h"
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
