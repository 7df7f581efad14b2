// A decoder keeps the action range it was trained on (the demos' 1st/99th percentiles) in its
// file, so a client maps its [-1, 1] outputs back onto the same actions.

#include <filesystem>

#include <gtest/gtest.h>

#include "core/error.h"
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

TEST(LatentDecoderTest, AProprioDecoderReadsTheStateAndKeepsItsStatistics) {
  DecoderOptions o;
  o.embed_dim = 8, o.heads = 2, o.hidden = 8, o.chunk_size = 2, o.action_dim = 1;
  o.proprio_dim = 4, o.axis_angle_at = 1;  // value 0, then an axis-angle: 1 + 9 features
  torch::manual_seed(5);
  LatentDecoder d(o);
  d->SetProprioStats(torch::full({10}, 0.5f), torch::full({10}, 2.0f));
  const std::string path = ::testing::TempDir() + "anyact_decoder_proprio.pt";
  SaveDecoder(d, path);
  LatentDecoder back = LoadDecoder(path);
  EXPECT_EQ(back->options().proprio_dim, 4);
  EXPECT_EQ(back->options().axis_angle_at, 1);
  EXPECT_TRUE(torch::equal(back->named_buffers()["proprio_std"], torch::full({10}, 2.0f)));
  const torch::Tensor v = torch::randn({1, 4, 8}), a = torch::randn({1, 4, 8});
  const torch::Tensor y1 = back->forward(v, a, torch::tensor({{1.f, 2.f, 3.f, 0.5f}}));
  const torch::Tensor y2 = back->forward(v, a, torch::tensor({{0.f, 2.f, 3.f, 0.5f}}));
  EXPECT_TRUE(torch::allclose(y1, d->forward(v, a, torch::tensor({{1.f, 2.f, 3.f, 0.5f}}))));
  EXPECT_FALSE(torch::allclose(y1, y2)) << "the state changes the chunk";
  EXPECT_THROW(back->forward(v, a), core::ConfigError);
  EXPECT_THROW(back->forward(v, a, torch::zeros({1, 2})), core::ConfigError);
}

}  // namespace
}  // namespace anyact::learning::decoders
