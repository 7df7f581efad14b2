// The policy's position convention and direct BC's pinned head: what training computes is what
// serving exports (UniVLA's reference code trains and serves with positions one apart, its
// issue #54), and a BC trunk always answers code 0.

#include <gtest/gtest.h>

#include "learning/policy/latent_policy.h"

namespace anyact::learning::policy {
namespace {

PolicyOptions Tiny() {
  PolicyOptions o;
  o.feature_dim = 8, o.num_patches = 4, o.vocab_size = 10, o.max_words = 5;
  o.dim = 16, o.layers = 1, o.heads = 2, o.ff_dim = 32;
  return o;
}

struct Inputs {
  torch::Tensor features, words, history;
};

Inputs Batch(int64_t b) {
  torch::manual_seed(3);
  return {torch::randn({b, 4, 8}), torch::randint(3, 10, {b, 5}),
          torch::tensor(std::vector<int64_t>{kNoHistory, 1, 2, 3}).repeat({b, 1})};
}

TEST(LatentPolicyTest, ExportGivesTheStatesGenerateServes) {
  torch::manual_seed(1);
  LatentPolicy p(Tiny());
  p->eval();
  const Inputs x = Batch(3);
  const PolicyOutput served = p->Generate(x.features, x.words, x.history, {.temperature = 0});
  const PolicyOutput trained = p->Export(x.features, x.words, x.history, served.tokens);
  EXPECT_TRUE(torch::allclose(served.action_embeddings, trained.action_embeddings, 1e-5, 1e-6));
  EXPECT_TRUE(torch::allclose(served.visual_embeddings, trained.visual_embeddings, 1e-5, 1e-6));
  // Other tokens give other action states: the export reads the tokens it is given.
  const torch::Tensor other = (served.tokens + 1).remainder(16);
  EXPECT_FALSE(torch::allclose(served.action_embeddings,
                               p->Export(x.features, x.words, x.history, other).action_embeddings));
}

TEST(LatentPolicyTest, ExportsLogitsAreTheTeacherForcedLogitsOfItsTokens) {
  // Joint training takes the token loss from Export's pass: it must be Logits' loss.
  torch::manual_seed(4);
  LatentPolicy p(Tiny());
  p->eval();
  const Inputs x = Batch(2);
  const torch::Tensor tokens = torch::tensor({{3, 1, 4, 1}, {5, 9, 2, 6}}, torch::kLong);
  torch::Tensor logits;
  p->Export(x.features, x.words, x.history, tokens, &logits);
  EXPECT_TRUE(torch::allclose(logits, p->Logits(x.features, x.words, x.history, tokens)));
}

TEST(LatentPolicyTest, TeacherForcedLogitsPredictEachTokenFromTheOnesBefore) {
  torch::manual_seed(2);
  LatentPolicy p(Tiny());
  p->eval();
  const Inputs x = Batch(2);
  const torch::Tensor targets = torch::tensor({{1, 2, 3, 4}, {5, 6, 7, 8}}, torch::kLong);
  const torch::Tensor a = p->Logits(x.features, x.words, x.history, targets);
  // Changing the last target changes no logit: position j sees targets before j only.
  torch::Tensor changed = targets.clone();
  changed.select(1, 3).fill_(0);
  EXPECT_TRUE(torch::allclose(a, p->Logits(x.features, x.words, x.history, changed)));
  // Changing the first target changes the later positions' logits, not the first's.
  changed = targets.clone();
  changed.select(1, 0).fill_(9);
  const torch::Tensor b = p->Logits(x.features, x.words, x.history, changed);
  EXPECT_TRUE(torch::allclose(a.select(1, 0), b.select(1, 0)));
  EXPECT_FALSE(torch::allclose(a.select(1, 1), b.select(1, 1)));
  // Greedy generation picks the argmax of the same logits at position 0.
  const PolicyOutput g = p->Generate(x.features, x.words, x.history, {.temperature = 0});
  EXPECT_TRUE(torch::equal(g.tokens.select(1, 0), a.select(1, 0).argmax(-1)));
}

TEST(LatentPolicyTest, APinnedHeadAlwaysAnswersCodeZero) {
  torch::manual_seed(4);
  LatentPolicy p(Tiny());
  p->PinTokensToZero();
  const Inputs x = Batch(8);
  std::vector<torch::Generator> gens;
  for (int i = 0; i < 8; ++i) gens.push_back(at::detail::createCPUGenerator(100 + i));
  const PolicyOutput sampled =
      p->Generate(x.features, x.words, x.history, {.temperature = 1.0, .top_p = 1.0}, &gens);
  EXPECT_TRUE(torch::equal(sampled.tokens, torch::zeros({8, 4}, torch::kLong)));
  for (const auto& item : p->named_parameters())
    if (item.key().find("head") == 0) {
      EXPECT_FALSE(item.value().requires_grad()) << item.key();
    }
}

}  // namespace
}  // namespace anyact::learning::policy
