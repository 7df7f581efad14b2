// A decoder keeps the action range it was trained on (the demos' 1st/99th percentiles) in its
// file, so a client maps its [-1, 1] outputs back onto the same actions.

#include <filesystem>

#include <gtest/gtest.h>

#include "learning/decoders/latent_decoder.h"

namespace anyact::learning::decoders {
namespace {

TEST(LatentDecoderTest, TheActionRangeTravelsInTheFile) {
  DecoderOptions o;
  o.embed_dim = 8, o.heads = 2, o.hidden = 8, o.chunk_size = 3, o.action_dim = 2;
  LatentDecoder d(o);
  EXPECT_TRUE(torch::equal(d->action_low(), -torch::ones({2})));
  d->SetActionRange(torch::tensor({-0.5f, 0.0f}), torch::tensor({0.25f, 1.0f}));
  const std::string path = ::testing::TempDir() + "anyact_decoder_range.pt";
  SaveDecoder(d, path);
  LatentDecoder back = LoadDecoder(path);
  EXPECT_TRUE(torch::equal(back->action_low(), torch::tensor({-0.5f, 0.0f})));
  EXPECT_TRUE(torch::equal(back->action_high(), torch::tensor({0.25f, 1.0f})));
  const torch::Tensor y = back->forward(torch::randn({1, 4, 8}), torch::randn({1, 4, 8}));
  EXPECT_EQ(y.sizes(), (std::vector<int64_t>{1, 3, 2}));
  EXPECT_LE(y.abs().max().item<float>(), 1.0f);
}

}  // namespace
}  // namespace anyact::learning::decoders
