// Frame pairs from HDF5 datasets: per-embodiment intervals (20 Hz arm, 10 Hz arm, navigation),
// features gathered from the right frames, words from the instruction.

#include "learning/lam/pair_dataset.h"

#include <filesystem>

#include <gtest/gtest.h>

#include "core/error.h"
#include "learning/datasets/hdf5_dataset.h"

namespace anyact::learning::lam {
namespace {

// Frame t of a demo is uniformly t (red channel), so features identify their frame.
Demo MakeDemo(const std::string& embodiment, float rate_hz, int steps) {
  Demo d;
  d.instruction = embodiment + " pick up the block";
  d.embodiment = embodiment;
  d.control_rate_hz = rate_hz;
  d.num_steps = steps;
  d.height = d.width = 8;
  d.frames.assign(static_cast<size_t>(steps) * 8 * 8 * 3, 0);
  for (int t = 0; t < steps; ++t)
    for (int p = 0; p < 64; ++p) d.frames[(t * 64 + p) * 3] = static_cast<uint8_t>(t);
  d.action_dim = 1;
  d.actions.assign(steps, 0.f);
  return d;
}

// Mean red value as the one "feature" of each of one patch.
class RedBackbone : public Backbone {
 public:
  torch::Tensor Encode(const torch::Tensor& frames) override {
    return frames.select(1, 0).mean({1, 2}).mul(255).view({-1, 1, 1});
  }
  int64_t num_patches() const override { return 1; }
  int64_t feature_dim() const override { return 1; }
  int64_t image_size() const override { return 8; }
  std::string name() const override { return "red"; }
};

TEST(PairDatasetTest, IntervalsPerEmbodimentAndGatheredFeatures) {
  const std::string path = ::testing::TempDir() + "anyact_pairs.hdf5";
  {
    auto w = DatasetWriter::Create(path);
    w.Write(MakeDemo("arm7", 20, 50));
    w.Write(MakeDemo("arm6", 10, 30));
    w.Write(MakeDemo("planar_nav", 5, 12));
  }
  PairDataset data = PairDataset::Load({path}, FramePairParams{}, 8);
  const auto summary = data.Summary();
  EXPECT_EQ(summary.at("arm7").k, 20);
  EXPECT_EQ(summary.at("arm7").pairs, 30);
  EXPECT_EQ(summary.at("arm6").k, 10);
  EXPECT_EQ(summary.at("arm6").pairs, 20);
  EXPECT_EQ(summary.at("planar_nav").k, 1);  // one step, whatever its recorded rate
  EXPECT_EQ(summary.at("planar_nav").pairs, 11);
  EXPECT_EQ(data.num_pairs(), 61);
  EXPECT_EQ(data.num_frames(), 92);

  RedBackbone backbone;
  data.ComputeFeatures(backbone);
  const auto tok = WordTokenizer::Build(data.Instructions());
  // Pair 0: arm7 (0, 20); pair 30: arm6 (0, 10); pair 55: nav (5, 6).
  const auto b = data.Gather({0, 30, 55}, &tok, 6);
  EXPECT_TRUE(torch::allclose(b.o_t.flatten(), torch::tensor({0.f, 0.f, 5.f})));
  EXPECT_TRUE(torch::allclose(b.o_tk.flatten(), torch::tensor({20.f, 10.f, 6.f})));
  EXPECT_EQ(b.words.sizes(), (std::vector<int64_t>{3, 6}));
  EXPECT_EQ(b.words[0][0].item<int64_t>(), WordTokenizer::kBegin);
  EXPECT_NE(b.words[0][1].item<int64_t>(), b.words[2][1].item<int64_t>());  // arm7 vs planar
  EXPECT_FALSE(data.Gather({1}, nullptr, 6).words.defined());
  // Every pair once, in order, in chunks of at most 25: 25 + 25 + 11.
  const auto chunks = data.InOrder(25);
  ASSERT_EQ(chunks.size(), 3u);
  EXPECT_EQ(chunks[2].size(), 11u);
  int64_t next = 0;
  for (const auto& c : chunks)
    for (int64_t id : c) EXPECT_EQ(id, next++);
  EXPECT_EQ(next, data.num_pairs());
  std::filesystem::remove(path);
}

TEST(PairDatasetTest, ActionOnlyDemoIsRejectedWithItsName) {
  const std::string path = ::testing::TempDir() + "anyact_pairs_noframes.hdf5";
  {
    auto w = DatasetWriter::Create(path);
    Demo d = MakeDemo("arm7", 20, 5);
    d.height = d.width = 0;
    d.frames.clear();
    w.Write(d);
  }
  try {
    PairDataset::Load({path}, FramePairParams{}, 8);
    FAIL();
  } catch (const core::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("demo 0"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace anyact::learning::lam
