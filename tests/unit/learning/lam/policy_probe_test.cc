// The policy path: tokens that split an action into codes by chance motion read as well as
// plain action tokens in the token probe, but a policy that cannot foresee the split predicts
// them wrong, and their decoded actions score below the plain tokens'. With history, a policy
// predicts tokens that persist from one pair to the next.

#include "learning/lam/policy_probe.h"

#include <filesystem>
#include <random>

#include <fmt/format.h>

#include <gtest/gtest.h>

#include "learning/datasets/hdf5_dataset.h"
#include "tests/unit/learning/lam/probe_fixtures.h"

namespace anyact::learning::lam {
namespace {

TEST(PolicyProbeTest, TokensSplitByUnforeseeableMotionDecodeWorseThroughAPolicy) {
  const std::string path = ::testing::TempDir() + "anyact_policy_probe.hdf5";
  std::mt19937 rng(7);
  {
    auto w = DatasetWriter::Create(path);
    for (int i = 0; i < 20; ++i) {
      // "go left": action 0 at 70% of the steps, else 1; "go right": action 2, else 1.
      Demo d = MakeDemo("planar_nav", 5, 41, i);
      d.instruction = i % 2 ? "go right" : "go left";
      for (float& a : d.actions) a = std::bernoulli_distribution(0.7)(rng) ? (i % 2 ? 2 : 0) : 1;
      w.Write(d);
    }
  }
  PairDataset data = PairDataset::Load({path}, FramePairParams{}, 4);
  MeanPixelBackbone backbone;  // black frames: the instruction is all the policy can read
  data.ComputeFeatures(backbone);
  // Plain: the action's id. Split: actions 0 and 2 each spread over 4 codes at random.
  auto plain = torch::zeros({data.num_pairs(), 1}, torch::kInt64);
  auto split = plain.clone();
  for (int64_t p = 0; p < data.num_pairs(); ++p) {
    const LamEpisode& e = data.episodes()[data.EpisodeOf(p)];
    const auto a = static_cast<int64_t>(e.actions[data.FramesOf(p).first][0].item<float>());
    plain[p][0] = a;
    split[p][0] = a == 1 ? 8 : a * 2 + std::uniform_int_distribution<int64_t>(0, 3)(rng);
  }
  ProbeOptions cv;
  cv.folds = 5;
  // The token probe cannot tell them apart: both hold the whole action.
  EXPECT_GT(ProbeTokens(data, plain, 16, cv).at(0).score, 0.99);
  EXPECT_GT(ProbeTokens(data, split, 16, cv).at(0).score, 0.99);

  const auto rows =
      ProbePolicyPaths(data, PolicyInputs(data), {{"plain", plain, 16}, {"split", split, 16}}, cv);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[2].tokens, "o_t + words (direct)");
  for (const ProbeRow& row : rows) ASSERT_EQ(row.results.size(), 1u) << row.tokens;
  const ProbeResult &p = rows[0].results[0], &s = rows[1].results[0], &d = rows[2].results[0];
  // The best a policy can do is the instruction's common action: about 0.7.
  EXPECT_GT(d.score, 0.6);
  EXPECT_LT(d.score, 0.8);
  EXPECT_NEAR(p.score, d.score, 0.03);
  EXPECT_NEAR(p.token_accuracy, p.score, 1e-9);  // one token, and it is the action
  // The split tokens' most likely code is action 1's one code (0.3 against 0.175 each).
  EXPECT_LT(s.score, 0.4);
  EXPECT_LT(s.token_accuracy, 0.4);
  EXPECT_EQ(s.test_pairs, d.test_pairs);
  // Fitted codes' majority: plain 0 or 2 at about 0.35 each; split code 8 at 0.3.
  EXPECT_GT(p.token_baseline, 0.25);
  EXPECT_LT(p.token_baseline, 0.45);

  const std::string table = TokenAccuracyTable({{"m", rows[0]}, {"m", rows[1]}});
  EXPECT_NE(table.find("| model | tokens | planar_nav |"), std::string::npos) << table;
  EXPECT_NE(table.find(
                fmt::format("| m | split | {:.3f} ({:.3f}) |", s.token_accuracy, s.token_baseline)),
            std::string::npos)
      << table;
  std::filesystem::remove(path);
}

TEST(PolicyProbeTest, HistoryTokensLetAPolicyPredictTokensThatPersist) {
  const std::string path = ::testing::TempDir() + "anyact_policy_history.hdf5";
  std::mt19937 rng(11);
  {
    auto w = DatasetWriter::Create(path);
    for (int i = 0; i < 20; ++i) {
      // One instruction and black frames; the action keeps its last value 9 steps in 10.
      Demo d = MakeDemo("planar_nav", 5, 41, i);
      d.instruction = "go";
      for (size_t t = 0; t < d.actions.size(); ++t) {
        const bool keep = t > 0 && std::bernoulli_distribution(0.9)(rng);
        d.actions[t] = keep ? d.actions[t - 1]
                            : static_cast<float>(std::uniform_int_distribution<int>(0, 2)(rng));
      }
      w.Write(d);
    }
  }
  PairDataset data = PairDataset::Load({path}, FramePairParams{}, 4);
  MeanPixelBackbone backbone;
  data.ComputeFeatures(backbone);
  const torch::Tensor previous = PreviousPairs(data);
  ASSERT_EQ(previous.size(0), data.num_pairs());
  int64_t firsts = 0;
  auto tokens = torch::zeros({data.num_pairs(), 1}, torch::kInt64);
  for (int64_t p = 0; p < data.num_pairs(); ++p) {
    const int64_t q = previous[p].item<int64_t>();
    if (q < 0) {
      ++firsts;
      EXPECT_EQ(data.FramesOf(p).first, 0);
    } else {
      EXPECT_EQ(data.EpisodeOf(q), data.EpisodeOf(p));
      EXPECT_EQ(data.FramesOf(q).second, data.FramesOf(p).first);
    }
    const LamEpisode& e = data.episodes()[data.EpisodeOf(p)];
    tokens[p][0] = static_cast<int64_t>(e.actions[data.FramesOf(p).first][0].item<float>());
  }
  EXPECT_EQ(firsts, 20);  // k = 1 for a discrete agent: only each episode's first pair

  ProbeOptions cv;
  cv.folds = 5;
  const auto plain = ProbePolicyPaths(data, PolicyInputs(data), {{"a", tokens, 16}}, cv, false);
  cv.history = true;
  const auto with = ProbePolicyPaths(data, PolicyInputs(data), {{"a", tokens, 16}}, cv, false);
  ASSERT_EQ(plain.size(), 1u);
  ASSERT_EQ(with.size(), 1u);
  const ProbeResult &p = plain[0].results.at(0), &h = with[0].results.at(0);
  // Without history the policy sees nothing that tells the action; with it, the last token is
  // right 9 times in 10 plus a third of the rest.
  EXPECT_LT(p.token_accuracy, 0.5);
  EXPECT_GT(h.token_accuracy, 0.85);
  EXPECT_GT(h.score, p.score + 0.3);
  EXPECT_EQ(h.test_pairs, p.test_pairs);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace anyact::learning::lam
