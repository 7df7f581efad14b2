// The latent action model at tiny sizes: shapes, stage-1 language conditioning, a stage-2 step
// that leaves the stage-1 codebook bit-identical, stage-2 codebook sizes, learning on a toy shift,
// and save/load.

#include "learning/lam/latent_action_model.h"

#include <filesystem>

#include <gtest/gtest.h>

#include "core/error.h"
#include "learning/lam/word_tokenizer.h"

namespace anyact::learning::lam {
namespace {

LamOptions Tiny(int stage, bool language = true) {
  LamOptions o;
  o.stage = stage;
  o.language = language;
  o.feature_dim = 8;
  o.num_patches = 9;
  o.model_dim = 16;
  o.heads = 2;
  o.ff_dim = 32;
  o.encoder_blocks = 2;
  o.decoder_blocks = 2;
  o.num_codes = 6;
  o.code_dim = 4;
  o.dead_after_batches = 1;  // restarts fire on every step, so a frozen codebook is tested hard
  o.vocab_size = 10;
  o.max_words = 5;
  o.text_layers = 1;
  return o;
}

torch::Tensor Words(int64_t b) { return torch::randint(3, 10, {b, 5}, torch::kInt64); }

TEST(LatentActionModelTest, ResidualDecoderStartsAsCopyingTheFirstFrame) {
  torch::manual_seed(12);
  LatentActionModel lam(Tiny(1));
  const auto o_t = torch::randn({2, 9, 8}), o_tk = torch::randn({2, 9, 8});
  LamOutput out = lam->forward(o_t, o_tk, Words(2));
  EXPECT_TRUE(torch::equal(out.prediction, o_t));
  EXPECT_NEAR(out.recon_loss.item<float>(), torch::mse_loss(o_t, o_tk).item<float>(), 1e-6);
  // One step later it predicts a change.
  out.loss.backward();
  torch::optim::SGD(lam->parameters(), 0.1).step();
  EXPECT_FALSE(torch::equal(lam->forward(o_t, o_tk, Words(2)).prediction, o_t));
}

TEST(LatentActionModelTest, StageOneShapesAndLanguage) {
  torch::manual_seed(10);
  LamOptions options = Tiny(1);
  options.residual = false;  // a zero-initialised output would hide the words at first
  LatentActionModel lam(options);
  const auto o_t = torch::randn({3, 9, 8}), o_tk = torch::randn({3, 9, 8});
  auto words = Words(3);
  LamOutput out = lam->forward(o_t, o_tk, words);
  EXPECT_EQ(out.prediction.sizes(), o_t.sizes());
  EXPECT_EQ(out.ti.indices.sizes(), (std::vector<int64_t>{3, 4}));
  EXPECT_FALSE(out.tc.has_value());
  EXPECT_TRUE(std::isfinite(out.loss.item<float>()));
  // The instruction reaches the prediction: other words, other output.
  lam->eval();
  const auto a = lam->forward(o_t, o_tk, words).prediction;
  words.select(1, 1).fill_(9);
  words.select(1, 2).fill_(4);
  const auto b = lam->forward(o_t, o_tk, words).prediction;
  EXPECT_FALSE(torch::allclose(a, b));
  // Padding is masked out: the same words with one more pad slot predict the same.
  auto padded = words.clone();
  padded.select(1, 4).fill_(WordTokenizer::kPad);
  EXPECT_TRUE(torch::allclose(lam->forward(o_t, o_tk, padded).prediction,
                              lam->forward(o_t, o_tk, padded.slice(1, 0, 4)).prediction, 1e-5,
                              1e-6));
  // Genie-style: no language needed.
  LatentActionModel genie(Tiny(1, false));
  EXPECT_EQ(genie->forward(o_t, o_tk).prediction.sizes(), o_t.sizes());
}

TEST(LatentActionModelTest, StageTwoStepLeavesStageOneCodebookBitIdentical) {
  torch::manual_seed(11);
  LatentActionModel s1(Tiny(1));
  const auto o_t = torch::randn({4, 9, 8}), o_tk = torch::randn({4, 9, 8});
  {
    torch::optim::AdamW opt(s1->parameters(), torch::optim::AdamWOptions(1e-3));
    LamOutput out = s1->forward(o_t, o_tk, Words(4));
    out.loss.backward();
    opt.step();
  }
  LatentActionModel s2 = MakeStage2(s1);
  EXPECT_TRUE(torch::equal(s2->vq_ti()->codebook(), s1->vq_ti()->codebook()));
  const auto codebook = s2->vq_ti()->codebook().clone();
  const auto queries = s2->queries_ti().clone();
  const auto new_codebook = s2->vq_tc()->codebook().clone();
  s2->train();
  torch::optim::AdamW opt(s2->TrainableParameters(),
                          torch::optim::AdamWOptions(1e-2).weight_decay(0.1));
  for (int step = 0; step < 3; ++step) {
    opt.zero_grad();
    LamOutput out = s2->forward(o_t + 0.1 * step, o_tk);
    ASSERT_TRUE(out.tc.has_value());
    EXPECT_EQ(out.tc->indices.sizes(), (std::vector<int64_t>{4, 4}));
    out.loss.backward();
    opt.step();
  }
  EXPECT_TRUE(torch::equal(s2->vq_ti()->codebook(), codebook));
  EXPECT_TRUE(torch::equal(s2->queries_ti(), queries));
  EXPECT_FALSE(torch::equal(s2->vq_tc()->codebook(), new_codebook));  // the new one trains
  // The trainable count excludes exactly the frozen stage-1 parts.
  const int64_t frozen = CountParameters(*s2) - CountParameters(*s2, true);
  const LamOptions o = Tiny(2);
  EXPECT_EQ(frozen, o.num_codes * o.code_dim + o.num_queries * o.model_dim +
                        2 * (o.model_dim * o.code_dim) + o.code_dim + o.model_dim);
}

TEST(LatentActionModelTest, StageTwoTakesItsOwnCodebookSizes) {
  torch::manual_seed(15);
  LamOptions small = Tiny(1);
  small.num_queries = 2, small.num_codes = 4;  // a stage 1 with less room than the TC codebook
  LatentActionModel s1(small);
  LatentActionModel s2 = MakeStage2(s1, false, false, 5, 9);
  const LamOptions& o = s2->options();
  EXPECT_EQ(o.TcQueries(), 5);
  EXPECT_EQ(o.TcCodes(), 9);
  EXPECT_EQ(o.LabelQueries(), 5);
  EXPECT_EQ(o.LabelCodes(), 9);
  EXPECT_EQ(s1->options().LabelCodes(), 4);
  EXPECT_EQ(s2->vq_ti()->codebook().sizes(), (std::vector<int64_t>{4, 4}));
  EXPECT_EQ(s2->vq_tc()->codebook().sizes(), (std::vector<int64_t>{9, 4}));
  // The rows of the decoder's action positions that stage 1 has (2 x 2) carry over.
  const auto pos = [](const LatentActionModel& m) {
    return m->named_parameters()["dec_action_pos"];
  };
  ASSERT_EQ(pos(s2).size(0), 2 + 5);
  EXPECT_TRUE(torch::equal(pos(s2).slice(0, 0, 4), pos(s1)));
  const auto o_t = torch::randn({3, 9, 8}), o_tk = torch::randn({3, 9, 8});
  LamOutput out = s2->forward(o_t, o_tk);
  EXPECT_EQ(out.ti.indices.sizes(), (std::vector<int64_t>{3, 2}));
  ASSERT_TRUE(out.tc.has_value());
  EXPECT_EQ(out.tc->indices.sizes(), (std::vector<int64_t>{3, 5}));
  EXPECT_LT(out.tc->indices.max().item<int64_t>(), 9);
  // The sizes survive a file; a frozen-encoder stage 2 takes them too.
  const std::string path = ::testing::TempDir() + "anyact_lam_tc_sizes.pt";
  SaveLam(s2, path);
  EXPECT_EQ(LoadLam(path)->options().TcQueries(), 5);
  EXPECT_EQ(LoadLam(path)->options().TcCodes(), 9);
  std::filesystem::remove(path);
  LatentActionModel frozen = MakeStage2(s1, true, false, 5, 9);
  EXPECT_EQ(frozen->forward(o_t, o_tk, Words(3)).tc->indices.sizes(), (std::vector<int64_t>{3, 5}));
  // Stage 1 has no TC sizes.
  small.tc_codes = 9;
  try {
    LatentActionModel bad(small);
    FAIL();
  } catch (const core::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("tc_codes=9"), std::string::npos) << e.what();
  }
  // A stage 2 with one TC code is refused by its own key, not the quantiser's.
  try {
    MakeStage2(s1, false, false, 4, 1);
    FAIL();
  } catch (const core::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("tc_codes=1"), std::string::npos) << e.what();
  }
}

TEST(LatentActionModelTest, FrozenStageOneEncoderKeepsTheStageOneTokens) {
  torch::manual_seed(14);
  LatentActionModel s1(Tiny(1));
  const auto o_t = torch::randn({4, 9, 8}), o_tk = torch::randn({4, 9, 8});
  const auto words = Words(4);
  LatentActionModel s2 = MakeStage2(s1, true);
  EXPECT_TRUE(s2->options().ReadsWords());
  EXPECT_FALSE(s2->options().UsesLanguage());  // the stage-2 encoder and decoder do not
  EXPECT_THROW(s2->forward(o_t, o_tk), c10::Error);
  s2->train();
  torch::optim::AdamW opt(s2->TrainableParameters(),
                          torch::optim::AdamWOptions(1e-2).weight_decay(0.1));
  for (int step = 0; step < 3; ++step) {
    opt.zero_grad();
    LamOutput out = s2->forward(o_t + 0.1 * step, o_tk, words);
    out.loss.backward();
    opt.step();
  }
  // The frozen copy holds stage 1's encoder side only (no decoder), still equal to stage 1's.
  const int64_t frozen = CountParameters(*s2) - CountParameters(*s2, true);
  const LamOptions o = Tiny(2);
  const auto s1_params = s1->named_parameters();
  int64_t copied = 0;
  for (const auto& p : s2->named_parameters()) {
    if (!p.key().starts_with("stage1.")) continue;
    const std::string name = p.key().substr(std::string("stage1.").size());
    EXPECT_FALSE(name.starts_with("dec") || name.starts_with("post")) << name;
    ASSERT_NE(s1_params.find(name), nullptr) << name;
    EXPECT_TRUE(torch::equal(*s1_params.find(name), p.value())) << name;
    copied += p.value().numel();
  }
  EXPECT_LT(copied, CountParameters(*s1));
  EXPECT_EQ(frozen, copied + o.model_dim * o.code_dim + o.model_dim);  // + post_ti
  s1->eval();
  s2->eval();
  const LamOutput a = s1->forward(o_t, o_tk, words), b = s2->forward(o_t, o_tk, words);
  EXPECT_TRUE(torch::equal(a.ti.indices, b.ti.indices));
  EXPECT_TRUE(torch::equal(a.ti.quantized, b.ti.quantized));
  ASSERT_TRUE(b.tc.has_value());
  // Stage-1 ids computed once stand in for the frozen encoder: the same tokens and prediction.
  const torch::Tensor ids = s2->StageOneIds(o_t, o_tk, words);
  EXPECT_TRUE(torch::equal(ids, a.ti.indices));
  const LamOutput c = s2->forward(o_t, o_tk, {}, {}, ids);
  EXPECT_TRUE(torch::equal(c.tc->indices, b.tc->indices));
  EXPECT_TRUE(torch::allclose(c.prediction, b.prediction, 1e-5, 1e-6));
  EXPECT_THROW(s1->forward(o_t, o_tk, words, {}, ids), c10::Error);
  EXPECT_THROW(s2->forward(o_t, o_tk, {}, {}, ids.slice(1, 0, 2)), c10::Error);
  // Other words change the TI tokens' input but never the task-centric path.
  auto other = words.clone();
  other.select(1, 0).fill_(9);
  EXPECT_TRUE(torch::equal(s2->forward(o_t, o_tk, other).tc->indices, b.tc->indices));
  // The switch survives a save and load, with the same predictions.
  const std::string path = ::testing::TempDir() + "anyact_lam_frozen_ti.pt";
  SaveLam(s2, path);
  LatentActionModel back = LoadLam(path);
  std::filesystem::remove(path);
  back->eval();
  EXPECT_TRUE(back->options().frozen_ti_encoder);
  EXPECT_EQ(CountParameters(*back, true), CountParameters(*s2, true));
  EXPECT_TRUE(torch::equal(back->forward(o_t, o_tk, words).prediction, b.prediction));
  // Only stage 2 of a language-conditioned model can have it.
  LamOptions bad = Tiny(1);
  bad.frozen_ti_encoder = true;
  EXPECT_THROW(LatentActionModel{bad}, core::ConfigError);
}

TEST(LatentActionModelTest, FreshStageTwoCopiesOnlyTheFrozenParts) {
  torch::manual_seed(15);
  LatentActionModel s1(Tiny(1));
  LatentActionModel s2 = MakeStage2(s1, true, true);
  const auto s1_params = s1->named_parameters();
  int64_t same = 0, fresh = 0;
  for (const auto& p : s2->named_parameters()) {
    const bool frozen = p.key().starts_with("stage1.") || p.key().starts_with("post_ti.");
    EXPECT_EQ(p.value().requires_grad(), !frozen) << p.key();
    const std::string name =
        p.key().starts_with("stage1.") ? p.key().substr(std::string("stage1.").size()) : p.key();
    const torch::Tensor* src = s1_params.find(name);
    if (frozen) {
      ASSERT_NE(src, nullptr) << name;
      EXPECT_TRUE(torch::equal(*src, p.value())) << name;
      ++same;
    } else if (src && name.starts_with("enc_blocks.") && name.ends_with("weight") &&
               src->dim() == 2) {
      // The TC encoder's matrices are new draws, not stage 1's.
      EXPECT_FALSE(torch::equal(*src, p.value())) << name;
      ++fresh;
    }
  }
  EXPECT_GT(same, 0);
  EXPECT_GT(fresh, 0);
  // Its TI tokens are still the stage-1 tokens.
  s1->eval();
  s2->eval();
  const auto o_t = torch::randn({3, 9, 8}), o_tk = torch::randn({3, 9, 8});
  const auto words = Words(3);
  EXPECT_TRUE(torch::equal(s1->forward(o_t, o_tk, words).ti.indices,
                           s2->forward(o_t, o_tk, words).ti.indices));
  EXPECT_THROW(MakeStage2(s1, false, true), core::ConfigError);  // fresh needs the frozen copy
}

TEST(LatentActionModelTest, LearnsAToyShift) {
  // o_t+k is o_t plus one of two offsets: the tokens must carry which one.
  torch::manual_seed(12);
  LamOptions o = Tiny(1, false);
  o.dead_after_batches = 20;
  LatentActionModel lam(o);
  torch::optim::AdamW opt(lam->parameters(), torch::optim::AdamWOptions(3e-3));
  float first = 0, last = 0;
  for (int step = 0; step < 150; ++step) {
    const auto o_t = torch::randn({16, 9, 8});
    const auto sign = (torch::randint(0, 2, {16, 1, 1}) * 2 - 1).to(torch::kFloat);
    const auto o_tk = o_t + sign * 1.5;
    opt.zero_grad();
    LamOutput out = lam->forward(o_t, o_tk);
    out.loss.backward();
    opt.step();
    (step == 0 ? first : last) = out.recon_loss.item<float>();
  }
  EXPECT_LT(last, 0.5f * first) << "first " << first << " last " << last;
}

TEST(LatentActionModelTest, SaveAndLoadRoundTrip) {
  torch::manual_seed(13);
  LatentActionModel s2 = MakeStage2(LatentActionModel(Tiny(1)));
  const std::string path = ::testing::TempDir() + "anyact_lam_roundtrip.pt";
  SaveLam(s2, path);
  LatentActionModel back = LoadLam(path);
  EXPECT_EQ(back->options().stage, 2);
  EXPECT_TRUE(back->vq_ti()->frozen());
  EXPECT_FALSE(back->vq_tc()->frozen());
  s2->eval();
  back->eval();
  const auto o_t = torch::randn({2, 9, 8}), o_tk = torch::randn({2, 9, 8});
  EXPECT_TRUE(torch::equal(s2->forward(o_t, o_tk).prediction, back->forward(o_t, o_tk).prediction));
  EXPECT_TRUE(back->options().residual);
  EXPECT_TRUE(back->options().difference_input);
  // The switches are kept either way.
  LamOptions plain = Tiny(1);
  plain.residual = plain.difference_input = false;
  SaveLam(LatentActionModel(plain), path);
  EXPECT_FALSE(LoadLam(path)->options().residual);
  EXPECT_FALSE(LoadLam(path)->options().difference_input);
  std::filesystem::remove(path);
  EXPECT_THROW(LoadLam(path), core::RuntimeError);
}

TEST(LatentActionModelTest, BadOptionsNameTheKey) {
  LamOptions o = Tiny(1);
  o.vocab_size = 0;
  try {
    LatentActionModel lam(o);
    FAIL();
  } catch (const core::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("vocab_size=0"), std::string::npos) << e.what();
  }
  o = Tiny(3);
  EXPECT_THROW(LatentActionModel{o}, core::ConfigError);
}

}  // namespace
}  // namespace anyact::learning::lam
