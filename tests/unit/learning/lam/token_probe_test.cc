// The token probe: tokens that encode the action score 1 on held-out episodes, constant tokens
// score the majority baseline; continuous actions get R^2, in all and per action dimension.

#include "learning/lam/token_probe.h"

#include <filesystem>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "core/error.h"
#include "learning/datasets/hdf5_dataset.h"
#include "tests/unit/learning/lam/probe_fixtures.h"

namespace anyact::learning::lam {
namespace {

TEST(TokenProbeTest, ActionTokensScoreOneConstantTokensScoreTheBaseline) {
  const std::string path = ::testing::TempDir() + "anyact_probe.hdf5";
  {
    auto w = DatasetWriter::Create(path);
    for (int i = 0; i < 10; ++i) w.Write(MakeDemo("planar_nav", 5, 21, i));
    for (int i = 0; i < 10; ++i) w.Write(MakeDemo("arm7", 2, 21, i));  // k = 2
  }
  const PairDataset data = PairDataset::Load({path}, FramePairParams{}, 4);
  // Token 0 of each pair: the action at t (nav) or a code of the mean action over [t, t+2).
  auto tokens = torch::zeros({data.num_pairs(), 4}, torch::kInt64);
  for (int64_t p = 0; p < data.num_pairs(); ++p) {
    const LamEpisode& e = data.episodes()[data.EpisodeOf(p)];
    const FramePair f = data.FramesOf(p);
    const float a = e.discrete ? e.actions[f.first][0].item<float>()
                               : e.actions.slice(0, f.first, f.second).sum().item<float>();
    tokens[p][0] = static_cast<int64_t>(a);  // sums of two actions in 0..3: 0..6
  }
  const auto good = ProbeTokens(data, tokens, 8);
  ASSERT_EQ(good.size(), 2u);
  for (const ProbeResult& r : good) {
    EXPECT_EQ(r.test_pairs, 2 * (r.discrete ? 20 : 19)) << r.embodiment;  // episodes 0 and 5
    EXPECT_GT(r.score, 0.99) << r.embodiment;
  }
  // Five folds: each one's scores averaged, every pair held out once.
  auto noisy = tokens.clone();
  noisy.select(1, 1).copy_(torch::randint(0, 8, {data.num_pairs()}, torch::kInt64));
  noisy.select(1, 0).masked_fill_(torch::rand({data.num_pairs()}) < 0.3, 7);
  ProbeOptions cv;
  cv.folds = 5;
  const auto all = ProbeTokens(data, noisy, 8, cv);
  ASSERT_EQ(all.size(), 2u);
  for (const ProbeResult& r : all) {
    double mean = 0;
    int64_t test = 0;
    for (int f = 0; f < 5; ++f) {
      ProbeOptions one;
      one.fold = f;
      for (const ProbeResult& fr : ProbeTokens(data, noisy, 8, one)) {
        if (fr.embodiment != r.embodiment) continue;
        mean += fr.score / 5, test += fr.test_pairs;
      }
    }
    EXPECT_NEAR(r.score, mean, 1e-12) << r.embodiment;
    EXPECT_LT(r.score, 0.99) << r.embodiment;  // the noise costs something
    EXPECT_EQ(test, r.test_pairs);
    EXPECT_EQ(r.test_pairs + r.train_pairs, 5 * 10 * (r.discrete ? 20 : 19));  // 10 episodes
  }
  cv.folds = 6;
  EXPECT_THROW(ProbeTokens(data, noisy, 8, cv), core::ConfigError);
  const auto none = ProbeTokens(data, torch::zeros_like(tokens), 8);
  for (const ProbeResult& r : none) {
    if (r.discrete) {
      EXPECT_LE(r.score, r.baseline + 1e-9);  // one class for all: at most the majority
      EXPECT_LT(r.score, 0.5);
    } else {
      EXPECT_LT(r.score, 0.05);  // the mean's R^2 is about 0
    }
  }
  std::filesystem::remove(path);
}

TEST(TokenProbeTest, PairsReadAnActionThatTwoTokensHoldTogether) {
  const std::string path = ::testing::TempDir() + "anyact_probe_pairs.hdf5";
  {
    auto w = DatasetWriter::Create(path);
    for (int i = 0; i < 10; ++i) w.Write(MakeDemo("planar_nav", 5, 41, i));
  }
  const PairDataset data = PairDataset::Load({path}, FramePairParams{}, 4);
  // Action a in 0..3: slot 2 holds its high bit, slots 0 and 1 its low bit as their XOR.
  torch::manual_seed(3);
  auto tokens = torch::zeros({data.num_pairs(), 4}, torch::kInt64);
  for (int64_t p = 0; p < data.num_pairs(); ++p) {
    const LamEpisode& e = data.episodes()[data.EpisodeOf(p)];
    const auto a = static_cast<int64_t>(e.actions[data.FramesOf(p).first][0].item<float>());
    const int64_t r = torch::randint(0, 2, {1}).item<int64_t>();
    tokens[p][0] = r, tokens[p][1] = r ^ (a & 1), tokens[p][2] = a >> 1;
  }
  ProbeOptions cv;
  cv.folds = 5;
  const auto linear = ProbeTokens(data, tokens, 16, cv);
  cv.pairs = true;
  const auto pairs = ProbeTokens(data, tokens, 16, cv);
  ASSERT_EQ(linear.size(), 1u);
  ASSERT_EQ(pairs.size(), 1u);
  EXPECT_GT(pairs[0].score, 0.99);
  EXPECT_LT(linear[0].score, 0.8);  // the high bit only: about 0.5
  // Side by side codebooks (ids offset by 16) and more inputs than rows (the dual solve).
  const auto wide = ProbeTokens(data, torch::cat({tokens, tokens + 16}, 1), 32, cv);
  EXPECT_GT(wide[0].score, 0.99);
}

TEST(TokenProbeTest, DimensionScoresSayWhichActionDimensionTheScoreComesFrom) {
  const std::string path = ::testing::TempDir() + "anyact_probe_dims.hdf5";
  {
    auto w = DatasetWriter::Create(path);
    for (int i = 0; i < 10; ++i) {
      Demo d = MakeDemo("arm6", 2, 21, i);  // k = 2
      d.action_dim = 3;
      d.actions.clear();
      for (int t = 0; t < d.num_steps; ++t) {
        d.actions.push_back(static_cast<float>((t * 7 + i) % 4));  // the tokens carry this one
        d.actions.push_back(static_cast<float>((t * 13 + i * 5) % 11) / 3.0f);  // not this one
        d.actions.push_back((t / 5 + i) % 2 ? 1.0f : -1.0f);  // an open/close command
      }
      w.Write(d);
    }
  }
  const PairDataset data = PairDataset::Load({path}, FramePairParams{}, 4);
  auto tokens = torch::zeros({data.num_pairs(), 1}, torch::kInt64);
  for (int64_t p = 0; p < data.num_pairs(); ++p) {
    const LamEpisode& e = data.episodes()[data.EpisodeOf(p)];
    const FramePair f = data.FramesOf(p);
    tokens[p][0] = static_cast<int64_t>(
        e.actions.slice(0, f.first, f.second).select(1, 0).sum().item<float>());
  }
  const auto one = ProbeTokens(data, tokens, 8);
  ASSERT_EQ(one.size(), 1u);
  const ProbeResult& r = one[0];
  ASSERT_EQ(r.dim_scores.size(), 3u);
  ASSERT_EQ(r.dim_shares.size(), 3u);
  EXPECT_GT(r.dim_scores[0], 0.99);
  EXPECT_LT(r.dim_scores[1], 0.2);
  EXPECT_NEAR(r.dim_shares[0] + r.dim_shares[1] + r.dim_shares[2], 1.0, 1e-9);
  // The score is the share-weighted sum of the dimensions' R^2; the motion score leaves out the
  // -1 / +1 dimension.
  double sum = 0;
  for (int d = 0; d < 3; ++d) sum += r.dim_shares[d] * r.dim_scores[d];
  EXPECT_NEAR(r.score, sum, 1e-9);
  ASSERT_TRUE(r.has_binary);
  EXPECT_NEAR(r.motion_score,
              (r.dim_shares[0] * r.dim_scores[0] + r.dim_shares[1] * r.dim_scores[1]) /
                  (r.dim_shares[0] + r.dim_shares[1]),
              1e-9);
  ProbeOptions cv;
  cv.folds = 5;
  const ProbeResult all = ProbeTokens(data, tokens, 8, cv)[0];
  double mean0 = 0;
  for (int f = 0; f < 5; ++f) {
    ProbeOptions fold;
    fold.fold = f;
    mean0 += ProbeTokens(data, tokens, 8, fold)[0].dim_scores[0] / 5;
  }
  EXPECT_NEAR(all.dim_scores[0], mean0, 1e-12);  // folds average per dimension
  const std::string summary = ProbeSummary({{"s2", {"TC (stage 2)", {r}}}});
  EXPECT_NE(
      summary.find(fmt::format("| s2 | TC (stage 2) | {:.3f} | {:.3f} |", r.score, r.motion_score)),
      std::string::npos)
      << summary;
  EXPECT_NE(summary.find("| arm6 R^2 | arm6 motion R^2 |"), std::string::npos) << summary;
  const std::string table = DimensionTable({{"s2", {"TC (stage 2)", {r}}}});
  EXPECT_NE(table.find("| model | tokens | embodiment | a0 R^2 (share) | a1 R^2 (share) | a2 R^2"),
            std::string::npos)
      << table;
  EXPECT_NE(table.find(fmt::format("| s2 | TC (stage 2) | arm6 | {:.3f} ({:.2f}) |",
                                   r.dim_scores[0], r.dim_shares[0])),
            std::string::npos)
      << table;
  std::filesystem::remove(path);
}

TEST(TokenProbeTest, FeatureChangeThatIsTheSummedActionScoresOne) {
  const std::string path = ::testing::TempDir() + "anyact_probe_features.hdf5";
  {
    auto w = DatasetWriter::Create(path);
    for (int i = 0; i < 10; ++i) {
      Demo d = MakeDemo("arm7", 2, 21, i);
      // Frame t shows the sum of the actions before t, so o_t+k - o_t is their sum over the pair.
      int sum = 0;
      for (int t = 0; t < d.num_steps; ++t) {
        std::fill_n(d.frames.begin() + t * 48, 48, static_cast<uint8_t>(sum));
        sum += static_cast<int>(d.actions[t]);
      }
      w.Write(d);
    }
  }
  PairDataset data = PairDataset::Load({path}, FramePairParams{}, 4);
  MeanPixelBackbone backbone;
  data.ComputeFeatures(backbone);
  const auto r = ProbeFeatures(data, FeatureInput::kChange);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_GT(r[0].score, 0.99);
  // o_t alone (the running sum) says little of the next actions, which cycle whatever it is.
  const auto current = ProbeFeatures(data, FeatureInput::kCurrent);
  ASSERT_EQ(current.size(), 1u);
  EXPECT_LT(current[0].score, 0.5);
  // The same probe on a constant input has nothing to read.
  const auto none = ProbeInputs(data, torch::ones({data.num_pairs(), 1}, torch::kDouble));
  EXPECT_LT(none[0].score, 0.05);
  std::filesystem::remove(path);
}

TEST(TokenProbeTest, LabelPairsSplitsThePredictionErrorsByEmbodiment) {
  const std::string path = ::testing::TempDir() + "anyact_probe_errors.hdf5";
  {
    auto w = DatasetWriter::Create(path);
    for (int i = 0; i < 8; ++i) {
      Demo d = MakeDemo(i % 2 ? "arm7" : "planar_nav", i % 2 ? 2 : 5, 21, i);
      int sum = 0;
      for (int t = 0; t < d.num_steps; ++t) {
        std::fill_n(d.frames.begin() + t * 48, 48, static_cast<uint8_t>(10 * sum));
        sum += static_cast<int>(d.actions[t]);
      }
      w.Write(d);
    }
  }
  PairDataset data = PairDataset::Load({path}, FramePairParams{}, 4);
  MeanPixelBackbone backbone;
  data.ComputeFeatures(backbone);
  LamOptions o;
  o.language = false;
  o.feature_dim = o.num_patches = 1;
  o.model_dim = 16, o.heads = 2, o.ff_dim = 32, o.code_dim = 8;
  o.encoder_blocks = o.decoder_blocks = 1;
  LatentActionModel lam(o);
  const PairLabels labels = LabelPairs(lam, data, nullptr);
  ASSERT_EQ(labels.by_embodiment.size(), 2u);
  int64_t pairs = 0;
  double copy = 0;
  for (const auto& [name, e] : labels.by_embodiment) {
    pairs += e.pairs;
    copy += e.copy * static_cast<double>(e.pairs);
    EXPECT_GT(e.copy, 0) << name;
    // A new residual model predicts o_t + 0: exactly the copy baseline.
    EXPECT_NEAR(e.recon, e.copy, 1e-6 * e.copy) << name;
  }
  EXPECT_EQ(pairs, data.num_pairs());
  EXPECT_NEAR(copy / static_cast<double>(pairs), labels.copy, 1e-9);
  EXPECT_FALSE(labels.pixels);
  const std::string table = ErrorTable(labels);
  EXPECT_NE(table.find("| arm7 | "), std::string::npos) << table;
  EXPECT_NE(table.find("| 1.000 |"), std::string::npos) << table;
  std::filesystem::remove(path);
}

TEST(TokenProbeTest, SummaryPutsEachEmbodimentInAColumn) {
  ProbeResult arm{"arm7", false, 10, 5, 0.25, 0}, nav{"planar_nav", true, 8, 4, 0.75, 0.5};
  const std::string table = ProbeSummary(
      {{"s2", {"TC (stage 2)", {arm, nav}}}, {"genie", {"genie (all change)", {nav}}}});
  EXPECT_NE(table.find("| model | tokens | arm7 R^2 | planar_nav accuracy |"), std::string::npos)
      << table;
  EXPECT_NE(table.find("| s2 | TC (stage 2) | 0.250 | 0.750 |"), std::string::npos) << table;
  EXPECT_NE(table.find("| genie | genie (all change) | - | 0.750 |"), std::string::npos) << table;
}

}  // namespace
}  // namespace anyact::learning::lam
