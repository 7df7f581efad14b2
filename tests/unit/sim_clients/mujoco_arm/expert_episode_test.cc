// The scripted expert under LIBERO's protocol on every embodiment: it solves a task, two runs
// from the same initial state end in the same state hash, OpenVLA's no-op filter keeps what it
// should, varied demos are fixed by their seed, and the filtered replay records a demo whose sizes
// match the embodiment.

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "sim_clients/mujoco_arm/expert_episode.h"
#include "sim_clients/mujoco_arm/suites.h"

namespace anyact::sim::arm {
namespace {

class ExpertEpisodeTest : public ::testing::TestWithParam<std::string> {};

TEST_P(ExpertEpisodeTest, SolvesATaskAndTheSameInitialStateGivesTheSameFinalHash) {
  ArmScene scene(ArmDesignByName(GetParam()), Task("spatial", 0));
  const EpisodeResult a = RunExpertEpisode(&scene, 7);
  EXPECT_TRUE(a.success) << GetParam() << " in " << a.steps << " steps";
  EXPECT_LE(a.steps, StepLimit("spatial", ArmDesignByName(GetParam()).control_rate_hz));
  ArmScene other(ArmDesignByName(GetParam()), Task("spatial", 0));
  RunExpertEpisode(&other, 3);  // a different episode in between changes nothing
  const EpisodeResult b = RunExpertEpisode(&other, 7);
  EXPECT_EQ(a.final_hash, b.final_hash);
  EXPECT_EQ(a.steps, b.steps);
  const EpisodeResult c = RunExpertEpisode(&other, 8);
  EXPECT_NE(a.final_hash, c.final_hash);
}

// With the wrist camera on, the demo holds its frames beside the embodiment camera's, which stay
// exactly as without it; the hand's view changes as the hand moves.
TEST_P(ExpertEpisodeTest, TheWristViewIsRecordedBesideTheCamerasFrames) {
  ArmScene scene(ArmDesignByName(GetParam()), Task("spatial", 0));
  const EpisodeResult r = RunExpertEpisode(&scene, 2);
  ASSERT_TRUE(r.success);
  const std::vector<Action> kept = DropNoOps(r.actions);
  OffscreenRenderer renderer(scene.robot().model(), {32, 32, false});
  const learning::Demo plain = ReplayAndRecord(&scene, 2, kept, &renderer);
  const learning::Demo both = ReplayAndRecord(&scene, 2, kept, &renderer, {}, {}, {}, true);
  EXPECT_TRUE(plain.views.empty());
  ASSERT_EQ(both.views.count("wristview"), 1u);
  const std::vector<uint8_t>& wrist = both.views.at("wristview");
  EXPECT_EQ(both.frames, plain.frames);
  ASSERT_EQ(wrist.size(), both.frames.size());
  EXPECT_NE(wrist, both.frames);
  const size_t frame = 32 * 32 * 3;
  EXPECT_FALSE(std::equal(wrist.begin(), wrist.begin() + frame, wrist.end() - frame))
      << "the wrist view did not change over the episode";
}

TEST_P(ExpertEpisodeTest, FilteredReplayRecordsADemoOfTheEmbodimentsShape) {
  const ArmDesign& design = ArmDesignByName(GetParam());
  ArmScene scene(design, Task("spatial", 0));
  const EpisodeResult r = RunExpertEpisode(&scene, 2);
  ASSERT_TRUE(r.success);
  const std::vector<Action> kept = DropNoOps(r.actions);
  EXPECT_LE(kept.size(), r.actions.size());
  OffscreenRenderer renderer(scene.robot().model(), {32, 32, false});
  const learning::Demo d = ReplayAndRecord(&scene, 2, kept, &renderer);
  EXPECT_TRUE(d.success);
  EXPECT_GT(d.num_steps, 20);
  EXPECT_EQ(d.embodiment, design.name);
  EXPECT_EQ(d.camera, design.camera);
  EXPECT_EQ(d.action_dim, ActionDim(design));
  EXPECT_EQ(d.actions.size(), static_cast<size_t>(d.num_steps * d.action_dim));
  EXPECT_EQ(d.frames.size(), static_cast<size_t>(d.num_steps) * 32 * 32 * 3);
  EXPECT_EQ(d.proprio.size(), static_cast<size_t>(d.num_steps) * 8);
  EXPECT_EQ(d.control_rate_hz, static_cast<float>(design.control_rate_hz));
  EXPECT_EQ(d.attributes.at("actions_used"), design.actions_recorded ? "true" : "false");
  EXPECT_EQ(d.instruction, Task("spatial", 0).instruction);
  // LIBERO's low-dimensional keys, consistent with proprio: the same position and fingers, a
  // unit quaternion of the proprio's axis-angle, one value per joint, and no sign flips.
  ASSERT_EQ(d.low_dim.size(), 4u);
  const auto& pos = d.low_dim.at("ee_pos");
  const auto& ori = d.low_dim.at("ee_ori");
  const auto& grip = d.low_dim.at("gripper_states");
  const auto& joints = d.low_dim.at("joint_states");
  EXPECT_EQ(pos.dim, 3);
  EXPECT_EQ(ori.dim, 4);
  EXPECT_EQ(grip.dim, 2);
  EXPECT_EQ(joints.dim, static_cast<int>(design.joints.size()));
  EXPECT_EQ(joints.values.size(), size_t(d.num_steps) * design.joints.size());
  for (int t = 0; t < d.num_steps; ++t) {
    SCOPED_TRACE("step " + std::to_string(t));
    const float* p = &d.proprio[size_t(t) * 8];
    const float* q = &ori.values[size_t(t) * 4];
    for (int i = 0; i < 3; ++i) EXPECT_EQ(pos.values[size_t(t) * 3 + i], p[i]);
    for (int i = 0; i < 2; ++i) EXPECT_EQ(grip.values[size_t(t) * 2 + i], p[6 + i]);
    EXPECT_NEAR(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3], 1.0, 1e-5);
    // The axis-angle is the quaternion's axis times its angle, up to the quaternion's sign.
    const double half = std::acos(std::clamp(std::abs(double(q[0])), 0.0, 1.0));
    const double s = std::sin(half), sign = q[0] < 0 ? -1 : 1;
    for (int i = 0; i < 3 && s > 1e-3; ++i)
      EXPECT_NEAR(sign * q[1 + i] / s * 2 * half, p[3 + i], 1e-3);
    if (t > 0) {
      double dot = 0;
      for (int i = 0; i < 4; ++i) dot += q[i] * q[i - 4];
      EXPECT_GT(dot, 0.9) << "ee_ori flipped sign";
    }
  }
}

TEST_P(ExpertEpisodeTest, VariedDemosSolveTheTaskAndTheirSeedFixesThem) {
  ArmScene scene(ArmDesignByName(GetParam()), Task("spatial", 0));
  const EpisodeResult exact = RunExpertEpisode(&scene, 7);
  ExpertParams varied;
  varied.variation = 1;
  varied.seed = 11;
  const EpisodeResult a = RunExpertEpisode(&scene, 7, varied);
  EXPECT_TRUE(a.success) << GetParam() << " in " << a.steps << " steps";
  const EpisodeResult again = RunExpertEpisode(&scene, 7, varied);
  EXPECT_EQ(a.final_hash, again.final_hash);
  EXPECT_EQ(a.actions, again.actions);
  varied.seed = 12;
  const EpisodeResult b = RunExpertEpisode(&scene, 7, varied);
  EXPECT_TRUE(b.success) << GetParam() << " in " << b.steps << " steps";
  // Another seed or no variation is another path from the same start.
  EXPECT_NE(a.actions, b.actions);
  EXPECT_NE(a.actions, exact.actions);
  // Variation 0 is the exact plan, whatever the seed.
  ExpertParams zero;
  zero.seed = 11;
  EXPECT_EQ(RunExpertEpisode(&scene, 7, zero).actions, exact.actions);
}

TEST_P(ExpertEpisodeTest, PerturbedRunsRecordTheExpertsCorrectionAndStillSolveTheTask) {
  ArmScene scene(ArmDesignByName(GetParam()), Task("spatial", 0));
  PerturbationParams p;
  p.share = 0.15;
  p.seed = 4;
  const EpisodeResult r = RunExpertEpisode(&scene, kDemoStateBase + 3, {}, p);
  EXPECT_TRUE(r.success) << GetParam() << " in " << r.steps << " steps";
  ASSERT_EQ(r.labels.size(), r.actions.size());
  EXPECT_GT(r.perturbed_steps, 0);
  int differ = 0;
  for (size_t i = 0; i < r.actions.size(); ++i) differ += r.actions[i] != r.labels[i] ? 1 : 0;
  EXPECT_EQ(differ, r.perturbed_steps);
  // The replay executes the perturbed commands (so it reaches the same end) and records labels.
  std::vector<Action> actions = r.actions, labels = r.labels;
  DropNoOps(&actions, &labels);
  const learning::Demo d =
      ReplayAndRecord(&scene, kDemoStateBase + 3, actions, nullptr, {}, {}, labels);
  EXPECT_TRUE(d.success);
  for (int t = 0; t < d.num_steps; ++t) {
    for (int k = 0; k < d.action_dim; ++k) {
      ASSERT_EQ(d.actions[t * d.action_dim + k], static_cast<float>(labels[t][k])) << t;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Embodiments, ExpertEpisodeTest,
                         ::testing::Values("arm7", "arm6", "arm5", "hand"));

TEST(NoOpFilterTest, DropsStillActionsUnlessTheGripperChanges) {
  const std::vector<Action> actions = {{0, 0, 0, 0, 0, 0, -1},    // first and still: dropped
                                       {0.2, 0, 0, 0, 0, 0, -1},  // moves: kept
                                       {0, 0, 0, 0, 0, 0, -1},  // still, gripper as before: dropped
                                       {0, 0, 0, 0, 0, 0, 1},  // still but the gripper closes: kept
                                       {0, 0, 5e-5, 0, 0, 0, 1},   // under 1e-4: dropped
                                       {0, 0, 2e-4, 0, 0, 0, 1}};  // over: kept
  const std::vector<Action> kept = DropNoOps(actions);
  ASSERT_EQ(kept.size(), 3u);
  EXPECT_EQ(kept[0], actions[1]);
  EXPECT_EQ(kept[1], actions[3]);
  EXPECT_EQ(kept[2], actions[5]);
  EXPECT_TRUE(IsNoOp({0, 0, 0, 0, 0, -1}, nullptr));
}

}  // namespace
}  // namespace anyact::sim::arm
