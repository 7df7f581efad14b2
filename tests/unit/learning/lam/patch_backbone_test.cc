// The patch backbone: shapes, masked-reconstruction pretraining that learns, freezing, save and
// load, and a TorchScript backbone written here with Module::define.

#include "learning/lam/patch_backbone.h"

#include <filesystem>

#include <gtest/gtest.h>

#include "core/error.h"

namespace anyact::learning::lam {
namespace {

PatchBackboneOptions Small() {
  PatchBackboneOptions o;
  o.image_size = 32;
  o.grid = 4;
  o.feature_dim = 16;
  o.width = 8;
  return o;
}

TEST(PatchBackboneTest, DefaultIs128PixelsTo8x8PatchesOf64) {
  torch::manual_seed(20);
  PatchEncoder enc(PatchBackboneOptions{});
  const auto f = enc->forward(torch::rand({2, 3, 128, 128}));
  EXPECT_EQ(f.sizes(), (std::vector<int64_t>{2, 64, 64}));
  PatchBackboneOptions bad;
  bad.image_size = 96;  // 96 / 8 = 12 is not a power of two
  EXPECT_THROW(PatchEncoder{bad}, core::ConfigError);
}

TEST(PatchBackboneTest, PretrainingLowersReconstructionError) {
  torch::manual_seed(21);
  PatchAutoencoder ae(Small());
  // Frames with a few coloured squares, so there is structure to learn.
  auto frames = torch::zeros({8, 3, 32, 32});
  for (int i = 0; i < 8; ++i) {
    frames[i].slice(1, 4 * (i % 4), 4 * (i % 4) + 12).slice(2, 8, 20).select(0, i % 3).fill_(1);
  }
  torch::optim::Adam opt(ae->parameters(), torch::optim::AdamOptions(3e-3));
  float first = 0, last = 0;
  for (int step = 0; step < 60; ++step) {
    opt.zero_grad();
    const auto loss = ae->PretrainLoss(frames);
    loss.backward();
    opt.step();
    (step == 0 ? first : last) = loss.item<float>();
  }
  EXPECT_LT(last, 0.5f * first) << first << " -> " << last;
}

TEST(PatchBackboneTest, FrozenSaveLoadGivesTheSameFeatures) {
  torch::manual_seed(22);
  PatchEncoder enc(Small());
  const std::string path = ::testing::TempDir() + "anyact_backbone.pt";
  SavePatchEncoder(enc, path);
  std::unique_ptr<Backbone> backbone = LoadBackbone(path);
  EXPECT_EQ(backbone->name(), "conv");
  EXPECT_EQ(backbone->num_patches(), 16);
  EXPECT_EQ(backbone->feature_dim(), 16);
  const auto frames = torch::rand({2, 3, 64, 64});  // resized to 32 inside
  const auto f = backbone->Encode(frames);
  EXPECT_FALSE(f.requires_grad());
  enc->eval();
  torch::NoGradGuard no_grad;
  const auto resized =
      torch::nn::functional::interpolate(frames, torch::nn::functional::InterpolateFuncOptions()
                                                     .size(std::vector<int64_t>{32, 32})
                                                     .mode(torch::kBilinear)
                                                     .align_corners(false));
  EXPECT_TRUE(torch::allclose(f, enc->forward(resized)));
  std::filesystem::remove(path);
}

TEST(PatchBackboneTest, TorchScriptBackboneFromAFeatureMap) {
  // A stand-in for a DINOv2 export: 4x4 average pooling as patches, channels as features.
  torch::jit::Module m("Pool");
  m.define(R"(
    def forward(self, x):
        b, c, h, w = x.size(0), x.size(1), x.size(2), x.size(3)
        return x.reshape([b, c, h // 4, 4, w // 4, 4]).mean([3, 5])
  )");
  const std::string path = ::testing::TempDir() + "anyact_pool.ts";
  m.save(path);
  std::unique_ptr<Backbone> b = LoadTorchScriptBackbone(path, 16, /*normalize=*/false);
  EXPECT_EQ(b->num_patches(), 16);
  EXPECT_EQ(b->feature_dim(), 3);
  auto frames = torch::zeros({1, 3, 16, 16});
  frames[0][1].slice(0, 0, 4).slice(1, 0, 4).fill_(1);  // green in the top-left patch
  const auto f = b->Encode(frames);
  EXPECT_FLOAT_EQ(f[0][0][1].item<float>(), 1.f);
  EXPECT_FLOAT_EQ(f[0][1][1].item<float>(), 0.f);
  // LoadBackbone falls through to TorchScript for files that are not ours.
  EXPECT_EQ(LoadBackbone(path)->feature_dim(), 3);
  std::filesystem::remove(path);
  EXPECT_THROW(LoadTorchScriptBackbone(path), core::RuntimeError);
}

TEST(PatchBackboneTest, FramesToTensorLayout) {
  std::vector<uint8_t> hwc(2 * 4 * 4 * 3, 0);
  hwc[(1 * 16 + 2 * 4 + 3) * 3 + 2] = 255;  // frame 1, row 2, col 3, blue
  const auto t = FramesToTensor(hwc.data(), 2, 4, 4, 4);
  EXPECT_EQ(t.sizes(), (std::vector<int64_t>{2, 3, 4, 4}));
  EXPECT_FLOAT_EQ(t[1][2][2][3].item<float>(), 1.f);
  EXPECT_FLOAT_EQ(t.sum().item<float>(), 1.f);
}

}  // namespace
}  // namespace anyact::learning::lam
