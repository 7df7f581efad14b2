// The navigation binding of sim::Environment: the expert's actions through Apply score exactly
// what Evaluator::Run scores for an agent replaying them (both protocols), a hold does not move,
// bad actions hold, STOP and the step limit end an episode, and the same episode gives the same
// state hashes.

#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/error.h"
#include "sim_clients/planar_nav/evaluate.h"
#include "sim_clients/planar_nav/nav_environment.h"

namespace anyact::sim::nav {
namespace {

// Three episodes (one path) of val_unseen, generated once for the whole suite.
const Split& TestSplit() {
  static const Split split = LoadOrGenerateSplit("", "val_unseen", 0.002);
  return split;
}

std::map<std::string, double> Metrics(const EpisodeOutcome& o) {
  return {o.metrics.begin(), o.metrics.end()};
}

std::vector<float> Id(Action a) { return {static_cast<float>(static_cast<int>(a))}; }

TEST(NavEnvironmentTest, TheExpertsActionsScoreWhatEvaluatorScores) {
  const Split& split = TestSplit();
  ASSERT_FALSE(split.episodes.empty());
  for (const bool oracle : {false, true}) {
    const std::unique_ptr<Environment> env =
        MakeNavEnvironment(split, {.image_size = 16, .stop_at_oracle_success = oracle});
    ASSERT_EQ(env->NumTasks(), static_cast<int>(split.episodes.size()));
    Evaluator evaluator({.stop_at_oracle_success = oracle});
    for (int i = 0; i < env->NumTasks(); ++i) {
      const Episode& episode = split.episodes[i];
      const GroundTruth& gt = split.ground_truth.at(episode.episode_id);
      const Agent replay = [&gt](const Pose&, int step) { return gt.actions[step]; };
      const EpisodeMetrics expected = evaluator.Run(episode, gt, &replay);
      env->Reset({.task = i});
      size_t applied = 0;
      while (!env->Done() && applied < gt.actions.size()) {
        EXPECT_EQ(env->Apply(Id(gt.actions[applied])).applied, Id(gt.actions[applied]));
        ++applied;
      }
      EXPECT_TRUE(env->Done());
      const EpisodeOutcome o = env->Outcome();
      EXPECT_EQ(o.task, std::to_string(episode.episode_id));
      EXPECT_EQ(o.steps, static_cast<int>(applied));
      EXPECT_TRUE(o.success) << "episode " << i << (oracle ? ", oracle protocol" : "");
      std::map<std::string, double> m = Metrics(o);
      ASSERT_EQ(m.size(), 7u);
      EXPECT_EQ(m["ne"], expected.navigation_error);
      EXPECT_EQ(m["sr"], expected.success);
      EXPECT_EQ(m["osr"], expected.oracle_success);
      EXPECT_EQ(m["tl"], expected.trajectory_length);
      EXPECT_EQ(m["spl"], expected.spl);
      EXPECT_EQ(m["ndtw"], expected.ndtw);
      EXPECT_EQ(m["sdtw"], expected.sdtw);
      if (oracle) {
        EXPECT_LT(applied, gt.actions.size()) << "the oracle protocol ends before the STOP";
      } else {
        EXPECT_EQ(applied, gt.actions.size());
        EXPECT_EQ(expected.steps_taken, gt.actions.size());
      }
    }
  }
}

TEST(NavEnvironmentTest, HoldDoesNotMoveAndCountsAsAStep) {
  const std::unique_ptr<Environment> env = MakeNavEnvironment(TestSplit());
  env->Reset({.task = 0});
  const uint64_t start = env->StateHash();
  for (int i = 0; i < 3; ++i) {
    const StepResult r = env->Hold();
    EXPECT_TRUE(r.applied.empty());
    EXPECT_FALSE(r.done);
  }
  EXPECT_EQ(env->StateHash(), start);
  EXPECT_EQ(env->Outcome().steps, 3);
  // Not exactly 0, as in Evaluator::Run: p_0 is the episode's start, later positions Box2D's
  // single-precision pose.
  EXPECT_LT(Metrics(env->Outcome())["tl"], 1e-6);
  EXPECT_EQ(env->Apply(Id(Action::kMoveForward)).applied, Id(Action::kMoveForward));
  EXPECT_NE(env->StateHash(), start);
}

TEST(NavEnvironmentTest, ABadActionHoldsAndANearIdRounds) {
  const std::unique_ptr<Environment> env = MakeNavEnvironment(TestSplit());
  env->Reset({.task = 0});
  const uint64_t start = env->StateHash();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const std::vector<std::vector<float>> bad = {{4},   {-1},    {3.5f}, {-0.6f},
                                               {nan}, {1e30f}, {1, 1}, {}};
  for (const std::vector<float>& a : bad) {
    const StepResult r = env->Apply(a);
    EXPECT_TRUE(r.applied.empty()) << "a bad action must hold";
    EXPECT_FALSE(r.done) << "a bad action must not STOP";
  }
  EXPECT_EQ(env->StateHash(), start);
  EXPECT_EQ(env->Outcome().steps, static_cast<int>(bad.size()));
  EXPECT_EQ(env->Apply(std::vector<float>{1.6f}).applied, Id(Action::kTurnLeft));
  EXPECT_NE(env->StateHash(), start);
  EXPECT_EQ(env->Apply(std::vector<float>{-0.4f}).applied, Id(Action::kStop));
  EXPECT_TRUE(env->Done());
}

TEST(NavEnvironmentTest, StopAndTheStepLimitEndTheEpisode) {
  const std::unique_ptr<Environment> env = MakeNavEnvironment(TestSplit(), {.max_steps = 5});
  env->Reset({.task = 1});
  EnvObservation obs;
  env->Observe(&obs);
  EXPECT_EQ(obs.width, 128);
  EXPECT_EQ(obs.height, 128);
  EXPECT_EQ(obs.rgb.size(), 128u * 128 * 3);
  EXPECT_TRUE(obs.proprio.empty());
  EXPECT_EQ(obs.instruction, TestSplit().episodes[1].instruction);
  for (int i = 0; i < 4; ++i) EXPECT_FALSE(env->Apply(Id(Action::kTurnRight)).done);
  EXPECT_TRUE(env->Hold().done);
  const uint64_t hash = env->StateHash();
  EXPECT_TRUE(env->Apply(Id(Action::kMoveForward)).done);
  EXPECT_EQ(env->StateHash(), hash);
  EXPECT_EQ(env->Outcome().steps, 5);
  EXPECT_FALSE(env->Outcome().success);
  // STOP at the start: the episode ends, short of the goal.
  env->Reset({.task = 1});
  EXPECT_TRUE(env->Apply(Id(Action::kStop)).done);
  EXPECT_FALSE(env->Outcome().success);
  EXPECT_EQ(Metrics(env->Outcome())["sr"], 0.0);
  EXPECT_GT(Metrics(env->Outcome())["ne"], 3.0);
}

TEST(NavEnvironmentTest, TheSameEpisodeAndActionsGiveTheSameStateHashes) {
  const std::unique_ptr<Environment> a = MakeNavEnvironment(TestSplit(), {.image_size = 16});
  const std::unique_ptr<Environment> b = MakeNavEnvironment(TestSplit(), {.image_size = 16});
  a->Reset({.task = 0});
  b->Reset({.task = 0});
  EXPECT_EQ(a->StateHash(), b->StateHash());
  for (Action act : {Action::kMoveForward, Action::kTurnLeft, Action::kMoveForward}) {
    a->Apply(Id(act));
    b->Apply(Id(act));
    EXPECT_EQ(a->StateHash(), b->StateHash());
  }
  // Another path starts elsewhere.
  const Split& split = TestSplit();
  for (int i = 1; i < static_cast<int>(split.episodes.size()); ++i) {
    if (split.episodes[i].trajectory_id == split.episodes[0].trajectory_id) continue;
    b->Reset({.task = i});
    a->Reset({.task = 0});
    EXPECT_NE(a->StateHash(), b->StateHash());
  }
}

TEST(NavEnvironmentTest, BadEpisodesAndSplitsNameTheKey) {
  const std::unique_ptr<Environment> env = MakeNavEnvironment(TestSplit());
  try {
    env->Reset({.task = env->NumTasks()});
    FAIL() << "task out of range accepted";
  } catch (const core::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("task=" + std::to_string(env->NumTasks())),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(env->Reset({.task = 0, .trial = 1}), core::ConfigError);
  try {
    LoadOrGenerateSplit("", "val_unsen", 0.002);
    FAIL() << "unknown split accepted";
  } catch (const core::ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("--nav=val_unsen"), std::string::npos) << what;
    EXPECT_NE(what.find("val_unseen"), std::string::npos) << what;
    EXPECT_NE(what.find("train"), std::string::npos) << what;
  }
  EXPECT_THROW(MakeNavEnvironment(TestSplit(), {.max_steps = 0}), core::ConfigError);
}

}  // namespace
}  // namespace anyact::sim::nav
