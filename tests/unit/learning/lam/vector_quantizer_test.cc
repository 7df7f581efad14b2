// The VQ layer: nearest code, straight-through gradient, commitment term, dead-code restarts,
// usage and perplexity.

#include "learning/lam/vector_quantizer.h"

#include <cmath>

#include <gtest/gtest.h>

#include "core/error.h"

namespace anyact::learning::lam {
namespace {

VectorQuantizer MakeVq(int64_t k, int64_t d, int64_t dead_after = 0) {
  VectorQuantizerOptions o;
  o.num_codes = k;
  o.code_dim = d;
  o.dead_after_batches = dead_after;
  o.init_from_data = false;  // the tests set or check the codebook themselves
  return VectorQuantizer(o);
}

// Sets the codebook to known values.
void SetCodebook(VectorQuantizer& vq, const torch::Tensor& codes) {
  torch::NoGradGuard no_grad;
  vq->codebook().copy_(codes);
}

TEST(VectorQuantizerTest, PicksTheNearestCode) {
  torch::manual_seed(1);
  auto vq = MakeVq(3, 2);
  SetCodebook(vq, torch::tensor({{0.f, 0.f}, {1.f, 0.f}, {0.f, 1.f}}));
  const auto z = torch::tensor({{{0.9f, 0.1f}, {0.1f, 0.2f}}, {{0.2f, 0.7f}, {0.6f, 0.45f}}});
  const VqOutput out = vq->forward(z);
  EXPECT_EQ(out.indices.sizes(), (std::vector<int64_t>{2, 2}));
  EXPECT_TRUE(torch::equal(out.indices, torch::tensor({{1, 0}, {2, 1}}, torch::kInt64)));
  EXPECT_TRUE(torch::allclose(out.quantized[1][0], torch::tensor({0.f, 1.f})));
}

TEST(VectorQuantizerTest, LookupGivesTheCodesForwardPicked) {
  torch::manual_seed(1);
  auto vq = MakeVq(3, 2);
  SetCodebook(vq, torch::tensor({{0.f, 0.f}, {1.f, 0.f}, {0.f, 1.f}}));
  const auto z = torch::tensor({{{0.9f, 0.1f}, {0.1f, 0.2f}}, {{0.2f, 0.7f}, {0.6f, 0.45f}}});
  vq->eval();
  const VqOutput picked = vq->forward(z), looked = vq->Lookup(picked.indices);
  EXPECT_TRUE(torch::equal(looked.indices, picked.indices));
  EXPECT_TRUE(torch::allclose(looked.quantized, picked.quantized));
  EXPECT_EQ(looked.quantized.sizes(), z.sizes());
  EXPECT_EQ(looked.loss.item<float>(), 0.f);
  EXPECT_THROW(vq->Lookup(torch::tensor({3}, torch::kInt64)), c10::Error);
  EXPECT_THROW(vq->Lookup(torch::tensor({-1}, torch::kInt64)), c10::Error);
}

TEST(VectorQuantizerTest, StraightThroughGradientReachesTheEncoderUnchanged) {
  torch::manual_seed(2);
  auto vq = MakeVq(4, 3);
  const auto z = torch::randn({5, 3}, torch::requires_grad());
  const VqOutput out = vq->forward(z);
  const auto upstream = torch::randn({5, 3});
  (out.quantized * upstream).sum().backward();
  // d(quantized)/dz is the identity: z's gradient is exactly the upstream gradient.
  EXPECT_TRUE(torch::equal(z.grad(), upstream));
  // And the forward value is the code, not z.
  EXPECT_TRUE(torch::allclose(out.quantized, vq->codebook().index_select(0, out.indices)));
}

TEST(VectorQuantizerTest, CommitmentValueAndGradient) {
  torch::manual_seed(3);
  auto vq = MakeVq(2, 2);
  SetCodebook(vq, torch::tensor({{0.f, 0.f}, {10.f, 10.f}}));
  const auto z = torch::tensor({{1.f, 2.f}, {9.f, 10.f}}, torch::requires_grad());
  const VqOutput out = vq->forward(z);
  // Residuals z - e: (1, 2) and (-1, 0); mean square over 4 elements = 6 / 4.
  EXPECT_NEAR(out.codebook_loss.item<double>(), 1.5, 1e-6);
  EXPECT_NEAR(out.commitment_loss.item<double>(), 0.25 * 1.5, 1e-6);
  EXPECT_NEAR(out.loss.item<double>(), 1.25 * 1.5, 1e-6);
  // The commitment term pulls z towards its code and gives the codebook no gradient.
  out.commitment_loss.backward();
  const auto expected = 0.25 * 2.0 / 4.0 * torch::tensor({{1.f, 2.f}, {-1.f, 0.f}});
  EXPECT_TRUE(torch::allclose(z.grad(), expected, 1e-6, 1e-7)) << z.grad();
  EXPECT_FALSE(vq->codebook().grad().defined() &&
               vq->codebook().grad().abs().sum().item<float>() > 0);
  // The codebook term moves codes and gives z none.
  z.mutable_grad().zero_();
  vq->forward(z).codebook_loss.backward();
  EXPECT_EQ(z.grad().abs().sum().item<float>(), 0.f);
  const auto code_grad = -2.0 / 4.0 * torch::tensor({{1.f, 2.f}, {-1.f, 0.f}});
  EXPECT_TRUE(torch::allclose(vq->codebook().grad(), code_grad, 1e-6, 1e-7))
      << vq->codebook().grad();
}

TEST(VectorQuantizerTest, RestartReplacesDeadCodesAndKeepsUsedOnes) {
  torch::manual_seed(4);
  auto vq = MakeVq(4, 2, /*dead_after=*/2);
  SetCodebook(vq, torch::tensor({{0.f, 0.f}, {1.f, 0.f}, {50.f, 50.f}, {-50.f, -50.f}}));
  vq->train();
  // Only codes 0 and 1 are near the batch; 2 and 3 stay idle.
  const auto z = torch::tensor({{0.1f, 0.f}, {0.9f, 0.1f}, {0.f, 0.1f}, {1.1f, 0.f}});
  vq->forward(z);
  EXPECT_TRUE(torch::equal(vq->idle_batches(), torch::tensor({0, 0, 1, 1}, torch::kInt64)));
  const auto before = vq->codebook().clone();
  vq->forward(z);  // second idle batch: 2 and 3 restart from rows of z
  const auto after = vq->codebook();
  EXPECT_TRUE(torch::equal(after[0], before[0]));
  EXPECT_TRUE(torch::equal(after[1], before[1]));
  for (int c : {2, 3}) {
    const auto match = (z - after[c]).abs().sum(1).eq(0).any().item<bool>();
    EXPECT_TRUE(match) << "code " << c << " = " << after[c] << " is not a row of the batch";
  }
  EXPECT_TRUE(torch::equal(vq->idle_batches(), torch::zeros({4}, torch::kInt64)));
  EXPECT_TRUE(torch::equal(vq->usage(), torch::tensor({4, 4, 0, 0}, torch::kInt64)));
  EXPECT_EQ(vq->CodesInUse(), 2);
}

TEST(VectorQuantizerTest, NoRestartsInEvalOrWhenFrozen) {
  torch::manual_seed(5);
  auto vq = MakeVq(4, 2, 1);
  const auto z = torch::randn({8, 2}) + 100;  // far from every code: one code takes all
  const auto before = vq->codebook().clone();
  vq->eval();
  vq->forward(z);
  EXPECT_TRUE(torch::equal(vq->codebook(), before));
  vq->train();
  vq->SetFrozen(true);
  vq->forward(z);
  EXPECT_TRUE(torch::equal(vq->codebook(), before));
  EXPECT_FALSE(vq->codebook().requires_grad());
  EXPECT_EQ(vq->CodesInUse(), 0);
  vq->SetFrozen(false);
  vq->forward(z);
  EXPECT_FALSE(torch::equal(vq->codebook(), before));  // three dead codes restarted
}

TEST(VectorQuantizerTest, FirstTrainingBatchInitialisesTheCodebook) {
  torch::manual_seed(6);
  VectorQuantizerOptions o;
  o.num_codes = 4;
  o.code_dim = 2;
  VectorQuantizer vq(o);
  const auto z = torch::randn({16, 2}) * 5 + 20;
  vq->eval();
  vq->forward(z);
  const auto untouched = vq->codebook().clone();
  EXPECT_LT(untouched.abs().max().item<float>(), 0.26f);  // eval mode does not initialise
  vq->train();
  vq->forward(z);
  for (int c = 0; c < 4; ++c)
    EXPECT_TRUE((z - vq->codebook()[c]).abs().sum(1).eq(0).any().item<bool>()) << c;
  const auto once = vq->codebook().clone();
  vq->forward(z + 100);  // a second batch does not re-initialise (restarts aside)
  EXPECT_TRUE(torch::equal(vq->codebook(), once));
}

TEST(VectorQuantizerTest, PerplexityOfUniformIsK) {
  auto vq = MakeVq(16, 4);
  const auto uniform = torch::arange(16, torch::kInt64).repeat({5});
  EXPECT_NEAR(vq->Perplexity(uniform), 16.0, 1e-9);
  EXPECT_NEAR(vq->Perplexity(torch::full({40}, 3, torch::kInt64)), 1.0, 1e-9);
  EXPECT_NEAR(vq->Perplexity(torch::tensor({0, 1, 0, 1}, torch::kInt64)), 2.0, 1e-9);
}

TEST(VectorQuantizerTest, BadOptionsNameTheKey) {
  VectorQuantizerOptions o;
  o.num_codes = 1;
  try {
    VectorQuantizer vq(o);
    FAIL();
  } catch (const core::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("num_codes=1"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace anyact::learning::lam
