// The arm binding of sim::Environment: Reset is RunExpertEpisode's start (settle steps included)
// and deterministic, Observe gives the embodiment's frame, proprio and instruction, the hold
// keeps pose and gripper in every action space, bad actions hold, the step limit ends an
// episode, and the expert's actions through Apply solve the task.

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "core/error.h"
#include "sim_clients/mujoco_arm/arm_environment.h"
#include "sim_clients/mujoco_arm/expert_episode.h"
#include "sim_clients/mujoco_arm/offscreen_renderer.h"
#include "sim_clients/mujoco_arm/suites.h"

namespace anyact::sim::arm {
namespace {

std::vector<float> Floats(const std::vector<double>& a) { return {a.begin(), a.end()}; }

std::vector<float> Proprio(Environment* env) {
  EnvObservation obs;
  env->Observe(&obs);
  return obs.proprio;
}

double Distance3(const std::vector<float>& a, const std::vector<float>& b) {
  return std::sqrt(std::pow(a[0] - b[0], 2) + std::pow(a[1] - b[1], 2) + std::pow(a[2] - b[2], 2));
}

TEST(ArmEnvironmentTest, ResetIsRunExpertEpisodesStartAndDeterministic) {
  const std::unique_ptr<Environment> env = MakeArmEnvironment("arm7", "spatial");
  EXPECT_EQ(env->NumTasks(), 10);
  EXPECT_TRUE(env->Done());  // no episode yet
  env->Reset({.task = 0, .trial = 4});
  const uint64_t first = env->StateHash();
  EXPECT_FALSE(env->Done());
  // The state the expert starts from: the initial state, then the no-op settle steps.
  ArmScene scene(ArmDesignByName("arm7"), Task("spatial", 0));
  scene.Reset(4);
  for (int i = 0; i < kSettleSteps; ++i) (void)scene.robot().Step(scene.robot().NoOp());
  EXPECT_EQ(first, scene.StateHash());
  env->Reset({.task = 0, .trial = 5});
  EXPECT_NE(env->StateHash(), first);
  env->Reset({.task = 1, .trial = 4});
  EXPECT_NE(env->StateHash(), first);
  env->Reset({.task = 0, .trial = 4});
  EXPECT_EQ(env->StateHash(), first);
}

TEST(ArmEnvironmentTest, BadEpisodesAndOptionsNameTheKeyAndValue) {
  const std::unique_ptr<Environment> env = MakeArmEnvironment("arm7", "spatial");
  try {
    env->Reset({.task = 10, .trial = 0});
    FAIL() << "task 10 accepted";
  } catch (const core::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("task=10"), std::string::npos) << e.what();
  }
  try {
    env->Reset({.task = 0, .trial = kInitialStatesPerTask});
    FAIL() << "trial 50 accepted";
  } catch (const core::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("trial=50"), std::string::npos) << e.what();
  }
  EXPECT_THROW(env->Reset({.task = 0, .trial = -1}), core::ConfigError);
  EXPECT_THROW(MakeArmEnvironment("arm9", "spatial"), core::ConfigError);
  EXPECT_THROW(MakeArmEnvironment("arm7", "spacial"), core::ConfigError);
  EXPECT_THROW(MakeArmEnvironment("arm7", "spatial", {.max_steps = kSettleSteps}),
               core::ConfigError);
}

TEST(ArmEnvironmentTest, ObserveGivesTheCameraFrameProprioAndInstruction) {
  const std::unique_ptr<Environment> env = MakeArmEnvironment("arm7", "spatial");
  env->Reset({.task = 2, .trial = 0});
  EnvObservation obs;
  env->Observe(&obs);
  EXPECT_EQ(obs.width, 128);
  EXPECT_EQ(obs.height, 128);
  ASSERT_EQ(obs.rgb.size(), 128u * 128 * 3);
  EXPECT_EQ(obs.proprio.size(), 8u);
  EXPECT_EQ(obs.instruction, Task("spatial", 2).instruction);
  // A rendered scene, not a blank buffer.
  const auto [lo, hi] = std::minmax_element(obs.rgb.begin(), obs.rgb.end());
  EXPECT_GT(*hi - *lo, 50);
  EXPECT_EQ(env->Outcome().task, Task("spatial", 2).name);
  // Another task is another scene: the renderer follows it.
  env->Reset({.task = 3, .trial = 0});
  EnvObservation other;
  env->Observe(&other);
  EXPECT_EQ(other.instruction, Task("spatial", 3).instruction);
  EXPECT_NE(other.rgb, obs.rgb);
  // The frame is the embodiment's camera on the scene as the expert starts from it.
  ArmScene scene(ArmDesignByName("arm7"), Task("spatial", 3));
  scene.Reset(0);
  for (int i = 0; i < kSettleSteps; ++i) (void)scene.robot().Step(scene.robot().NoOp());
  OffscreenRenderer renderer(scene.robot().model(), {128, 128, false});
  std::vector<uint8_t> rgb;
  renderer.Render(scene.robot().model(), scene.robot().data(), "agentview", &rgb);
  EXPECT_EQ(other.rgb, rgb);
}

// Every action space: delta pose (arm7), delta position + yaw (arm6), joint deltas (arm5).
class ArmHoldTest : public ::testing::TestWithParam<std::string> {};

TEST_P(ArmHoldTest, HoldKeepsThePoseAndTheClosedGripper) {
  const std::unique_ptr<Environment> env = MakeArmEnvironment(GetParam(), "spatial");
  env->Reset({.task = 0, .trial = 0});
  const int n = ActionDim(ArmDesignByName(GetParam()));
  const std::vector<float> open = Proprio(env.get());
  // Close the gripper on nothing, then hold.
  std::vector<float> close(n, 0.0f);
  close.back() = 1;
  for (int i = 0; i < 10; ++i) EXPECT_EQ(env->Apply(close).applied, close);
  const std::vector<float> start = Proprio(env.get());
  EXPECT_LT(start[6] + start[7], 0.5 * (open[6] + open[7])) << "the gripper did not close";
  for (int i = 0; i < 20; ++i) {
    const StepResult r = env->Hold();
    ASSERT_EQ(r.applied.size(), static_cast<size_t>(n));
    EXPECT_EQ(r.applied.back(), 1.0f) << "the hold must keep the gripper closed";
    for (int k = 0; k + 1 < n; ++k) EXPECT_EQ(r.applied[k], 0.0f);
    const std::vector<float> now = Proprio(env.get());
    EXPECT_LT(Distance3(now, start), 1e-3) << "hold " << i;
    EXPECT_LT(now[6] + now[7], 0.5 * (open[6] + open[7])) << "hold " << i;
  }
  EXPECT_EQ(env->Outcome().steps, 30);
}

INSTANTIATE_TEST_SUITE_P(ActionSpaces, ArmHoldTest, ::testing::Values("arm7", "arm6", "arm5"));

TEST(ArmEnvironmentTest, ABadActionHoldsAndReportsTheHold) {
  const std::unique_ptr<Environment> env = MakeArmEnvironment("arm7", "spatial");
  env->Reset({.task = 0, .trial = 0});
  const std::vector<float> hold_open = {0, 0, 0, 0, 0, 0, -1};
  EXPECT_EQ(env->Hold().applied, hold_open);  // nothing applied yet: open, as the settle steps
  const std::vector<float> close = {0, 0, 0, 0, 0, 0, 1};
  EXPECT_EQ(env->Apply(close).applied, close);
  const std::vector<float> start = Proprio(env.get());
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  const std::vector<std::vector<float>> bad = {
      {0.5f, 0, 0},                 // wrong size
      {},                           // empty
      {0.5f, 0, 0, 0, 0, 0, 0, 0},  // one too many
      {nan, 0, 0, 0, 0, 0, -1},     // not finite
      {0.5f, 0, 0, 0, 0, 0, inf}};  // not finite, the gripper
  for (const std::vector<float>& a : bad) {
    const StepResult r = env->Apply(a);
    EXPECT_EQ(r.applied, close) << "a bad action must hold, gripper unchanged";
    EXPECT_FALSE(r.done);
  }
  EXPECT_LT(Distance3(Proprio(env.get()), start), 1e-3);
  EXPECT_EQ(env->Outcome().steps, 2 + static_cast<int>(bad.size()));
  // In range after clipping: what was executed is the clipped action.
  const std::vector<float> clipped = {1, 0, 0, 0, 0, 0, -1};
  EXPECT_EQ(env->Apply(std::vector<float>{3, 0, 0, 0, 0, 0, -7}).applied, clipped);
}

TEST(ArmEnvironmentTest, TheStepLimitCountsTheSettleStepsAndEndsTheEpisode) {
  // 15 steps, 10 of them the settle steps: 5 for the client.
  const std::unique_ptr<Environment> env =
      MakeArmEnvironment("arm7", "spatial", {.image_size = 64, .max_steps = kSettleSteps + 5});
  env->Reset({.task = 0, .trial = 0});
  const std::vector<float> up = {0, 0, 0.2f, 0, 0, 0, -1};
  for (int i = 0; i < 4; ++i) EXPECT_FALSE(env->Apply(up).done) << "step " << i;
  EXPECT_TRUE(env->Hold().done);
  EXPECT_TRUE(env->Done());
  // Done: nothing more runs.
  const uint64_t hash = env->StateHash();
  const StepResult after = env->Apply(up);
  EXPECT_TRUE(after.done);
  EXPECT_TRUE(after.applied.empty());
  EXPECT_TRUE(env->Hold().done);
  EXPECT_EQ(env->StateHash(), hash);
  const EpisodeOutcome o = env->Outcome();
  EXPECT_FALSE(o.success);
  EXPECT_EQ(o.steps, 5);
  ASSERT_EQ(o.metrics.size(), 1u);
  EXPECT_EQ(o.metrics[0].first, "sim_steps");
  EXPECT_EQ(o.metrics[0].second, kSettleSteps + 5);
  EnvObservation obs;
  env->Observe(&obs);
  EXPECT_EQ(obs.rgb.size(), 64u * 64 * 3);
  // The default limit is the suite's.
  const std::unique_ptr<Environment> full = MakeArmEnvironment("arm7", "spatial");
  full->Reset({.task = 0, .trial = 0});
  int steps = 0;
  while (!full->Done()) {
    full->Hold();
    ++steps;
  }
  EXPECT_EQ(steps + kSettleSteps, StepLimit("spatial", 20));
  EXPECT_FALSE(full->Outcome().success);
}

TEST(ArmEnvironmentTest, TheExpertsActionsThroughApplySolveTheTask) {
  ArmScene scene(ArmDesignByName("arm7"), Task("spatial", 0));
  const EpisodeResult expert = RunExpertEpisode(&scene, 7);
  ASSERT_TRUE(expert.success);
  const std::unique_ptr<Environment> env = MakeArmEnvironment("arm7", "spatial");
  env->Reset({.task = 0, .trial = 7});
  size_t applied = 0;
  for (const Action& a : expert.actions) {
    if (env->Done()) break;
    const std::vector<float> action = Floats(a);
    EXPECT_EQ(env->Apply(action).applied, action);
    ++applied;
  }
  EXPECT_TRUE(env->Done());
  const EpisodeOutcome o = env->Outcome();
  EXPECT_TRUE(o.success);
  EXPECT_EQ(o.task, Task("spatial", 0).name);
  // Float actions are the expert's to 1e-7: the same episode, give or take a step.
  EXPECT_NEAR(static_cast<double>(applied), static_cast<double>(expert.actions.size()), 2.0);
  EXPECT_EQ(o.steps, static_cast<int>(applied));
}

}  // namespace
}  // namespace anyact::sim::arm
