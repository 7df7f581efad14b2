// Training steps from feature-cached demos: chunks padded with the demo's last action, whole demos
// held out for validation (the same ones at every --fraction), and caches from another backbone,
// or missing labels, refused with the demo named.

#include <filesystem>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "core/error.h"
#include "learning/datasets/hdf5_dataset.h"
#include "learning/policy/step_data.h"
#include "tests/support/message_of.h"

namespace anyact::learning::policy {
namespace {

constexpr char kId[] = "00000000000000aa";

// Demo i has steps + i steps whose action is (demo, step) and features of value i.
Demo MakeDemo(int i, int steps, bool labelled) {
  Demo d;
  d.instruction = "put the bowl on the plate";
  d.embodiment = "arm7";
  d.num_steps = steps;
  d.action_dim = 2;
  for (int t = 0; t < steps; ++t) d.actions.insert(d.actions.end(), {float(i), float(t)});
  if (labelled) {
    d.latent.num_tokens = 4, d.latent.num_codes = 16, d.latent.k = 1, d.latent.model = "lam";
    for (int t = 0; t < steps; ++t)
      for (int j = 0; j < 4; ++j) {
        d.latent.tokens.push_back((t + j) % 16);
        d.latent.history.push_back(t == 0 ? -1 : (t - 1 + j) % 16);
      }
  }
  return d;
}

std::string File(const std::string& name, int demos, bool labelled, const std::string& id = kId) {
  const std::string path = ::testing::TempDir() + "anyact_steps_" + name;
  std::filesystem::remove(path);
  DatasetWriter w = DatasetWriter::Create(path);
  for (int i = 0; i < demos; ++i) w.Write(MakeDemo(i, 3 + i, labelled));
  for (int i = 0; i < demos; ++i) {
    PatchFeatures f;
    f.num_patches = 2, f.dim = 2, f.backbone = id;
    f.half.assign(size_t(3 + i) * 4, 0x3c00);  // 1.0
    w.WriteFeatures(i, f);
  }
  return path;
}

lam::WordTokenizer Words() { return lam::WordTokenizer::Build({"put the bowl on the plate"}); }

TEST(StepDataTest, ChunksRepeatTheLastActionPastTheEnd) {
  const StepData s =
      StepData::Load({File("chunk.h5", 1, true)}, {.backbone_id = kId, .chunk_size = 4}, Words());
  ASSERT_EQ(s.num_steps(), 3);
  const StepBatch b = s.Gather({1});
  // Step 1 of a 3-step demo: actions 1, 2, then 2 twice.
  const torch::Tensor t = b.chunk[0].select(1, 1);
  EXPECT_TRUE(torch::equal(t, torch::tensor({1.f, 2.f, 2.f, 2.f}))) << t;
  EXPECT_TRUE(b.first.eq(false).all().item<bool>());
  EXPECT_TRUE(s.Gather({0}).first[0].item<bool>());
  EXPECT_TRUE(torch::equal(s.Gather({2}).tokens[0], torch::tensor({2, 3, 4, 5}, torch::kLong)));
  EXPECT_FLOAT_EQ(b.features.mean().item<float>(), 1.0f);
}

// The demo (its first action value) of each step.
std::set<int> DemosOf(const StepData& s, const std::vector<int64_t>& steps) {
  std::set<int> demos;
  for (int64_t id : steps) demos.insert(int(s.Gather({id}).chunk[0][0][0].item<float>()));
  return demos;
}

TEST(StepDataTest, WholeDemosAreHeldOutAndStayHeldOutAtEveryFraction) {
  const std::string file = File("split.h5", 20, true);
  const StepData all = StepData::Load({file}, {.backbone_id = kId, .chunk_size = 1}, Words());
  const std::set<int> train = DemosOf(all, all.train_steps()), val = DemosOf(all, all.val_steps());
  EXPECT_EQ(val.size(), 1u);  // 5% of 20
  EXPECT_EQ(train.size(), 19u);
  for (int d : val) EXPECT_FALSE(train.contains(d));
  const StepData tenth =
      StepData::Load({file}, {.backbone_id = kId, .chunk_size = 1, .fraction = 0.1}, Words());
  EXPECT_EQ(DemosOf(tenth, tenth.val_steps()), val);
  const std::set<int> few = DemosOf(tenth, tenth.train_steps());
  EXPECT_EQ(few.size(), 2u);  // ceil(0.1 x 19)
  for (int d : few) EXPECT_TRUE(train.contains(d));
  EXPECT_EQ(tenth.summary().at("arm7").demos, 3);
}

TEST(StepDataTest, RefusesAnotherBackbonesCacheAndMissingLabels) {
  const std::string other = File("other.h5", 2, true, "00000000000000bb");
  const std::string why = testing::MessageOf<core::ConfigError>(
      [&] { StepData::Load({other}, {.backbone_id = kId}, Words()); });
  EXPECT_NE(why.find("00000000000000bb"), std::string::npos) << why;
  EXPECT_NE(why.find("demo 0"), std::string::npos) << why;
  const std::string unlabelled = File("unlabelled.h5", 2, false);
  EXPECT_NE(testing::MessageOf<core::ConfigError>([&] {
              StepData::Load({unlabelled}, {.backbone_id = kId}, Words());
            }).find("anyact label"),
            std::string::npos);
  // BC needs no labels.
  EXPECT_EQ(
      StepData::Load({unlabelled}, {.backbone_id = kId, .labels = false, .chunk_size = 2}, Words())
          .num_steps(),
      7);
  EXPECT_NE(testing::MessageOf<core::ConfigError>([&] {
              StepData::Load({unlabelled}, {.backbone_id = kId, .embodiment = "arm6"}, Words());
            }).find("no demo of arm6"),
            std::string::npos);
}

TEST(StepDataTest, FramesReplaceFeaturesForATrainedBackbone) {
  const std::string path = ::testing::TempDir() + "anyact_steps_frames.h5";
  std::filesystem::remove(path);
  {
    DatasetWriter w = DatasetWriter::Create(path);
    Demo d = MakeDemo(0, 3, false);
    d.height = d.width = 4;
    for (int t = 0; t < 3; ++t) d.frames.insert(d.frames.end(), 48, uint8_t(100 * t));
    w.Write(d);  // no features cached: frames alone must do
  }
  const StepData s =
      StepData::Load({path}, {.labels = false, .chunk_size = 1, .frame_size = 2}, Words());
  const StepBatch b = s.Gather({0, 2});
  EXPECT_FALSE(b.features.defined());
  ASSERT_EQ(b.frames.sizes(), (std::vector<int64_t>{2, 3, 2, 2}));
  EXPECT_FLOAT_EQ(b.frames[0].max().item<float>(), 0.0f);
  EXPECT_NEAR(b.frames[1].min().item<float>(), 200.0 / 255, 1e-6);
  // Without frames, the frames path names what is missing.
  const std::string none = File("no_frames.h5", 1, false);
  EXPECT_NE(testing::MessageOf<core::ConfigError>([&] {
              StepData::Load({none}, {.labels = false, .frame_size = 2}, Words());
            }).find("frames"),
            std::string::npos);
}

}  // namespace
}  // namespace anyact::learning::policy
