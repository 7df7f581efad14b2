#include "embodiments/sdk/chunk_ensembler.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include <gtest/gtest.h>

#include "core/error.h"

namespace anyact::embodiments::sdk {
namespace {

ActionChunk Chunk(int chunk_size, int action_dim, std::vector<float> values) {
  return ActionChunk{chunk_size, action_dim, std::move(values)};
}

// A chunk whose every row is `id`, as a navigation decoder would return.
ActionChunk Constant(int chunk_size, float id) {
  return Chunk(chunk_size, 1, std::vector<float>(static_cast<size_t>(chunk_size), id));
}

TEST(ChunkEnsemblerTest, BinaryColumnsSnapTheMeanToTheNearerEnd) {
  // Column 1 is a gripper in [-1, 1]: chunks that disagree mid-transition give a mean of about
  // 0.05, executed as closed; column 0 keeps its mean.
  ChunkEnsembler ensembler({.snap = {{.column = 1, .low = -1, .high = 1}}});
  ensembler.Add(0, Chunk(2, 2, {0, -1, 0, -1}));
  ensembler.Add(1, Chunk(2, 2, {1, 1, 1, 1}));
  const std::vector<float> a = *ensembler.ActionAt(1);
  EXPECT_NEAR(a[0], 1 / (1 + std::exp(-0.1)), 1e-6);
  EXPECT_EQ(a[1], 1.0f);
  ensembler.Reset();
  ensembler.Add(0, Chunk(2, 2, {0.5f, -0.2f, 0.5f, -0.2f}));
  EXPECT_EQ(ensembler.ActionAt(0), (std::vector<float>{0.5f, -1.0f}));
  // From a spec: the gripper column of the arms, none for navigation's ids, and a navigating
  // robot with continuous actions (a base's stop) snaps its own.
  EmbodimentSpec arm;
  arm.kind = EmbodimentKind::kArm;
  arm.actions = {{.name = "dx"}, {.name = "gripper", .low = 0, .high = 2, .binary = true}};
  const EnsembleParams p = EnsembleParamsFor(arm, 0.1);
  ASSERT_EQ(p.snap.size(), 1u);
  EXPECT_EQ(p.snap[0].column, 1);
  EXPECT_EQ(p.snap[0].high, 2.0f);
  arm.kind = EmbodimentKind::kNavigation;
  arm.action_type = "velocity";
  EXPECT_EQ(EnsembleParamsFor(arm, 0.1).snap.size(), 1u);
  arm.action_type = "discrete";
  EXPECT_TRUE(EnsembleParamsFor(arm, 0.1).snap.empty());
}

TEST(ChunkEnsemblerTest, SingleChunkReturnsItsRows) {
  ChunkEnsembler ensembler;
  ensembler.Add(10, Chunk(3, 2, {1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(ensembler.ActionAt(9), std::nullopt);  // before the chunk's step
  EXPECT_EQ(ensembler.ActionAt(10), (std::vector<float>{1, 2}));
  EXPECT_EQ(ensembler.ActionAt(11), (std::vector<float>{3, 4}));
  EXPECT_EQ(ensembler.ActionAt(12), (std::vector<float>{5, 6}));
  EXPECT_EQ(ensembler.ActionAt(13), std::nullopt);  // past its last row
}

TEST(ChunkEnsemblerTest, TwoOverlappingChunksGiveTheExpWeightedMean) {
  ChunkEnsembler ensembler;
  ensembler.Add(0, Chunk(4, 1, {0, 1, 2, 3}));
  ensembler.Add(2, Chunk(4, 1, {10, 11, 12, 13}));
  // Step 2: the newest chunk (age 0, weight 1) says 10; the one from step 0 (age 2 steps,
  // weight exp(-0.2) = 0.8187307531) says 2. (1 * 10 + 0.8187307531 * 2) / 1.8187307531.
  auto at2 = ensembler.ActionAt(2);
  ASSERT_TRUE(at2.has_value());
  EXPECT_NEAR((*at2)[0], 6.3986719785, 1e-5);
  // Step 3: 11 and 3, same weights: (11 + 0.8187307531 * 3) / 1.8187307531.
  auto at3 = ensembler.ActionAt(3);
  ASSERT_TRUE(at3.has_value());
  EXPECT_NEAR((*at3)[0], 7.3986719785, 1e-5);
  // Step 4: only the newest chunk covers it.
  EXPECT_EQ(ensembler.ActionAt(4), (std::vector<float>{12}));
}

TEST(ChunkEnsemblerTest, ThreeConsecutiveChunksWeightByAge) {
  ChunkEnsembler ensembler;
  ensembler.Add(0, Chunk(3, 2, {0, 0, 0, 0, 3, -3}));
  ensembler.Add(1, Chunk(3, 2, {0, 0, 6, -6, 0, 0}));
  ensembler.Add(2, Chunk(3, 2, {9, -9, 0, 0, 0, 0}));
  // Weights 1, exp(-0.1) = 0.9048374180, exp(-0.2) = 0.8187307531; sum 2.7235681711.
  // (9 * 1 + 6 * 0.9048374180 + 3 * 0.8187307531) / 2.7235681711 = 16.8852167673 / 2.7235681711.
  auto at2 = ensembler.ActionAt(2);
  ASSERT_TRUE(at2.has_value());
  EXPECT_NEAR((*at2)[0], 6.1996674, 1e-5);
  EXPECT_NEAR((*at2)[1], -6.1996674, 1e-5);
}

// Chunks decoded at steps s (every `period` steps) from a smooth ramp and applied with the
// runner's latency: the executed action must follow the ramp, never jump back at a new chunk.
TEST(ChunkEnsemblerTest, RampChunksGiveAContinuousAction) {
  constexpr int kChunk = 8;
  constexpr float kStep = 0.25f;
  auto ramp = [](uint32_t t) { return std::min(kStep * static_cast<float>(t), 10.f); };
  for (int period : {1, 2, 3}) {
    ChunkEnsembler ensembler;
    std::optional<float> previous;
    for (uint32_t t = 0; t < 80; ++t) {
      // The reply for the observation of step t - 2 arrives at step t.
      if (t >= 2 && (t - 2) % period == 0) {
        const uint32_t s = t - 2;
        ActionChunk chunk{kChunk, 2, {}};
        for (int i = 0; i < kChunk; ++i) {
          chunk.values.push_back(ramp(s + i));
          chunk.values.push_back(-ramp(s + i));
        }
        ensembler.Add(s, chunk);
      }
      auto action = ensembler.ActionAt(t);
      if (t < 2) {
        EXPECT_EQ(action, std::nullopt);
        continue;
      }
      ASSERT_TRUE(action.has_value()) << "period " << period << " step " << t;
      EXPECT_NEAR((*action)[0], ramp(t), 1e-5) << "period " << period << " step " << t;
      EXPECT_NEAR((*action)[1], -ramp(t), 1e-5);
      if (previous) {
        EXPECT_LE(std::fabs((*action)[0] - *previous), kStep + 1e-5)
            << "jump at period " << period << " step " << t;
        EXPECT_GE((*action)[0], *previous - 1e-5) << "moved back at step " << t;
      }
      previous = (*action)[0];
    }
  }
}

// Each new chunk disagrees with the last by 2 * kOffset: executing the newest chunk alone
// would jump by that much at every step; the ensemble spreads it.
TEST(ChunkEnsemblerTest, EnsemblingSmoothsDisagreeingChunks) {
  constexpr int kChunk = 8;
  constexpr float kStep = 0.1f, kOffset = 1.f;
  ChunkEnsembler ensembler;
  std::optional<float> previous;
  float worst = 0;
  for (uint32_t t = 0; t < 40; ++t) {
    const float offset = t % 2 == 0 ? kOffset : -kOffset;
    ActionChunk chunk{kChunk, 1, {}};
    for (int i = 0; i < kChunk; ++i) chunk.values.push_back(kStep * (t + i) + offset);
    ensembler.Add(t, chunk);
    const float action = ensembler.ActionAt(t).value()[0];
    if (previous && t >= kChunk) worst = std::max(worst, std::fabs(action - *previous) - kStep);
    previous = action;
  }
  // Alternating offsets weigh out to about 5% once kChunk chunks overlap: jumps of ~0.1, not 2.
  EXPECT_LT(worst, 0.2f * kOffset);
}

TEST(ChunkEnsemblerTest, NoCoveringChunkGivesNullopt) {
  ChunkEnsembler ensembler;
  EXPECT_EQ(ensembler.ActionAt(0), std::nullopt);
  ensembler.Add(5, Chunk(2, 1, {1, 2}));
  EXPECT_EQ(ensembler.ActionAt(4), std::nullopt);
  EXPECT_EQ(ensembler.stored(), 1u);  // a chunk for later steps is kept
  EXPECT_EQ(ensembler.ActionAt(7), std::nullopt);
}

TEST(ChunkEnsemblerTest, OldChunksAreDropped) {
  ChunkEnsembler ensembler;
  ensembler.Add(0, Chunk(4, 1, {0, 0, 0, 0}));
  ensembler.Add(1, Chunk(4, 1, {5, 5, 5, 5}));
  EXPECT_EQ(ensembler.stored(), 2u);
  // Step 4 is past the first chunk's last row (3): it no longer votes and is freed.
  EXPECT_EQ(ensembler.ActionAt(4), (std::vector<float>{5}));
  EXPECT_EQ(ensembler.stored(), 1u);
  EXPECT_EQ(ensembler.ActionAt(5), std::nullopt);
  EXPECT_EQ(ensembler.stored(), 0u);
}

TEST(ChunkEnsemblerTest, KeepsAtMostChunkSizeChunksByDefault) {
  ChunkEnsembler ensembler;
  for (uint32_t s = 0; s < 10; ++s) ensembler.Add(s, Constant(4, static_cast<float>(s)));
  EXPECT_EQ(ensembler.stored(), 4u);
}

TEST(ChunkEnsemblerTest, MaxChunksBoundsTheEnsemble) {
  ChunkEnsembler ensembler({.max_chunks = 2});
  ensembler.Add(0, Constant(4, 100));
  ensembler.Add(1, Constant(4, 0));
  ensembler.Add(2, Constant(4, 1));
  EXPECT_EQ(ensembler.stored(), 2u);
  // Only the chunks of steps 1 and 2: (1 * 1 + exp(-0.1) * 0) / (1 + exp(-0.1)) = 0.5249792.
  EXPECT_NEAR(ensembler.ActionAt(2).value()[0], 0.5249792, 1e-5);
}

TEST(ChunkEnsemblerTest, SameStepReplacesTheChunk) {
  ChunkEnsembler ensembler;
  ensembler.Add(3, Constant(2, 1));
  ensembler.Add(3, Constant(2, 7));
  EXPECT_EQ(ensembler.stored(), 1u);
  EXPECT_EQ(ensembler.ActionAt(3), (std::vector<float>{7}));
}

TEST(ChunkEnsemblerTest, DiscreteVoteIsWeighted) {
  ChunkEnsembler ensembler({.discrete = true});
  ensembler.Add(0, Constant(4, 3));
  ensembler.Add(1, Constant(4, 3.2f));  // rounds to id 3
  ensembler.Add(2, Constant(4, 5));
  // Id 3: exp(-0.2) + exp(-0.1) = 1.7236 beats id 5: 1. A mean would give 3.8.
  EXPECT_EQ(ensembler.ActionAt(2), (std::vector<float>{3}));
  ensembler.Add(3, Constant(4, 5));
  // Id 5: 1 + exp(-0.1) = 1.9048 beats id 3: exp(-0.2) + exp(-0.3) = 1.5595.
  EXPECT_EQ(ensembler.ActionAt(3), (std::vector<float>{5}));
}

TEST(ChunkEnsemblerTest, DiscreteTieGoesToTheNewestChunk) {
  {
    ChunkEnsembler ensembler({.decay = 0, .discrete = true});
    ensembler.Add(0, Constant(4, 1));
    ensembler.Add(1, Constant(4, 4));
    EXPECT_EQ(ensembler.ActionAt(1), (std::vector<float>{4}));
  }
  {
    ChunkEnsembler ensembler({.decay = 0, .discrete = true});
    ensembler.Add(0, Constant(4, 4));
    ensembler.Add(1, Constant(4, 1));
    EXPECT_EQ(ensembler.ActionAt(1), (std::vector<float>{1}));
  }
  {
    // 7 and 8 tie at 2 votes, the newest (9) lost: the newest chunk among the tied wins.
    ChunkEnsembler ensembler({.decay = 0, .discrete = true, .max_chunks = 5});
    const float ids[] = {7, 7, 8, 8, 9};
    for (uint32_t s = 0; s < 5; ++s) ensembler.Add(s, Constant(8, ids[s]));
    EXPECT_EQ(ensembler.ActionAt(4), (std::vector<float>{8}));
  }
}

TEST(ChunkEnsemblerTest, ShapeMismatchThrows) {
  ChunkEnsembler ensembler;
  ensembler.Add(0, Chunk(2, 2, {0, 0, 0, 0}));
  EXPECT_THROW(ensembler.Add(1, Chunk(2, 1, {0, 0})), core::ConfigError);
  EXPECT_THROW(ensembler.Add(1, Chunk(1, 2, {0, 0})), core::ConfigError);
  EXPECT_THROW(ensembler.Add(1, Chunk(2, 2, {0, 0, 0})), core::ConfigError);  // malformed
  EXPECT_EQ(ensembler.stored(), 1u);
  ensembler.Reset();
  EXPECT_EQ(ensembler.stored(), 0u);
  EXPECT_EQ(ensembler.ActionAt(0), std::nullopt);
  EXPECT_THROW(ensembler.Add(0, Chunk(2, 1, {0, 0})), core::ConfigError);  // same robot
  EXPECT_THROW(ChunkEnsembler().Add(0, Chunk(0, 1, {})), core::ConfigError);
}

}  // namespace
}  // namespace anyact::embodiments::sdk
