#include "learning/lam/latent_action_model.h"

#include <algorithm>
#include <string>

#include "core/error.h"

namespace anyact::learning::lam {
namespace {

constexpr char kOptionsKey[] = "anyact_lam_options";

torch::Tensor SmallRandom(std::vector<int64_t> shape) { return torch::randn(shape) * 0.02; }

BlockOptions Blocks(const LamOptions& o) { return {o.model_dim, o.heads, o.ff_dim, o.dropout}; }

// Copies every tensor of from into the tensor of to with the same name and shape.
void CopyTensors(const torch::OrderedDict<std::string, torch::Tensor>& from,
                 torch::OrderedDict<std::string, torch::Tensor> to) {
  for (const auto& item : from) {
    torch::Tensor* dst = to.find(item.key());
    if (dst && dst->sizes() == item.value().sizes()) dst->copy_(item.value());
  }
}

// The options as one tensor (field order is the file format).
torch::Tensor PackOptions(const LamOptions& o) {
  return torch::tensor(std::vector<double>{static_cast<double>(o.stage),
                                           o.language ? 1.0 : 0.0,
                                           double(o.feature_dim),
                                           double(o.num_patches),
                                           double(o.model_dim),
                                           double(o.heads),
                                           double(o.ff_dim),
                                           double(o.encoder_blocks),
                                           double(o.decoder_blocks),
                                           double(o.num_queries),
                                           double(o.num_codes),
                                           double(o.code_dim),
                                           o.commitment,
                                           double(o.dead_after_batches),
                                           o.dropout,
                                           double(o.vocab_size),
                                           double(o.max_words),
                                           double(o.text_layers),
                                           double(o.target_dim),
                                           o.residual ? 1.0 : 0.0,
                                           o.difference_input ? 1.0 : 0.0,
                                           o.frozen_ti_encoder ? 1.0 : 0.0,
                                           double(o.tc_queries),
                                           double(o.tc_codes)},
                       torch::kDouble);
}

LamOptions UnpackOptions(const torch::Tensor& t) {
  auto v = [&](int i) { return t[i].item<double>(); };
  auto n = [&](int i) { return static_cast<int64_t>(v(i)); };
  LamOptions o;
  o.stage = static_cast<int>(n(0));
  o.language = v(1) != 0;
  o.feature_dim = n(2), o.num_patches = n(3), o.model_dim = n(4), o.heads = n(5);
  o.ff_dim = n(6), o.encoder_blocks = n(7), o.decoder_blocks = n(8), o.num_queries = n(9);
  o.num_codes = n(10), o.code_dim = n(11), o.commitment = v(12), o.dead_after_batches = n(13);
  o.dropout = v(14), o.vocab_size = n(15), o.max_words = n(16), o.text_layers = n(17);
  o.target_dim = t.numel() > 18 ? n(18) : 0;           // files from before the pixel-target option
  o.residual = t.numel() > 19 && v(19) != 0;           // and from before the residual decoder
  o.difference_input = t.numel() > 20 && v(20) != 0;   // and from before the difference input
  o.frozen_ti_encoder = t.numel() > 21 && v(21) != 0;  // and from before the frozen TI encoder
  o.tc_queries = t.numel() > 22 ? n(22) : 0;           // and from before the stage-2 sizes
  o.tc_codes = t.numel() > 23 ? n(23) : 0;
  return o;
}

}  // namespace

void LamOptions::Validate() const {
  auto bad = [](const char* key, auto value, const char* why) {
    throw core::ConfigError("latent action model", key, std::to_string(value), why);
  };
  if (stage != 1 && stage != 2) bad("stage", stage, "must be 1 or 2");
  if (feature_dim < 1) bad("feature_dim", feature_dim, "must be >= 1");
  if (num_patches < 1) bad("num_patches", num_patches, "must be >= 1");
  if (heads < 1 || model_dim < 1 || model_dim % heads != 0)
    bad("model_dim", model_dim, "must be a positive multiple of heads");
  if (ff_dim < 1) bad("ff_dim", ff_dim, "must be >= 1");
  if (encoder_blocks < 1) bad("encoder_blocks", encoder_blocks, "must be >= 1");
  if (decoder_blocks < 1) bad("decoder_blocks", decoder_blocks, "must be >= 1");
  if (num_queries < 1) bad("num_queries", num_queries, "must be >= 1");
  if (tc_queries < 0) bad("tc_queries", tc_queries, "must be >= 0 (0: num_queries)");
  if (tc_codes < 0 || tc_codes == 1) bad("tc_codes", tc_codes, "must be 0 (num_codes) or >= 2");
  if (stage == 1 && (tc_queries > 0 || tc_codes > 0))
    bad(tc_queries > 0 ? "tc_queries" : "tc_codes", std::max(tc_queries, tc_codes),
        "is a stage-2 size");
  if (code_dim < 1) bad("code_dim", code_dim, "must be >= 1");
  if (!(dropout >= 0 && dropout < 1)) bad("dropout", dropout, "must be in [0, 1)");
  if (frozen_ti_encoder && (stage != 2 || !language))
    bad("frozen_ti_encoder", 1, "needs stage 2 of a language-conditioned stage-1 model");
  if (ReadsWords()) {
    if (vocab_size < 4) bad("vocab_size", vocab_size, "stage 1 with language needs a vocabulary");
    if (max_words < 2) bad("max_words", max_words, "must be >= 2");
    if (text_layers < 1) bad("text_layers", text_layers, "must be >= 1");
  }
  if (target_dim < 0) bad("target_dim", target_dim, "must be >= 0 (0: feature targets)");
  VectorQuantizerOptions{num_codes, code_dim, commitment, dead_after_batches}.Validate();
  VectorQuantizerOptions{TcCodes(), code_dim, commitment, dead_after_batches}.Validate();
}

LatentActionModelImpl::LatentActionModelImpl(const LamOptions& options, bool tokens_only)
    : options_(options) {
  options_.Validate();
  const LamOptions& o = options_;
  const int64_t e = o.model_dim, n = o.num_queries;
  const VectorQuantizerOptions vq{o.num_codes, o.code_dim, o.commitment, o.dead_after_batches};
  const VectorQuantizerOptions vq_tc{o.TcCodes(), o.code_dim, o.commitment, o.dead_after_batches};
  enc_in_ = register_module("enc_in", torch::nn::Linear(o.feature_dim, e));
  enc_pos_ = register_parameter("enc_pos", SmallRandom({o.num_patches, e}));
  frame_emb_ = register_parameter("frame_emb", SmallRandom({2, e}));
  if (!o.frozen_ti_encoder) queries_ti_ = register_parameter("queries_ti", SmallRandom({n, e}));
  enc_blocks_ = register_module("enc_blocks", torch::nn::ModuleList());
  for (int64_t i = 0; i < o.encoder_blocks; ++i)
    enc_blocks_->push_back(SpatialTemporalBlock(Blocks(o)));
  enc_norm_ = register_module("enc_norm", torch::nn::LayerNorm(torch::nn::LayerNormOptions({e})));
  if (o.frozen_ti_encoder) {
    LamOptions s1 = o;
    s1.stage = 1, s1.frozen_ti_encoder = false, s1.tc_queries = s1.tc_codes = 0;
    stage1_ = register_module("stage1", std::make_shared<LatentActionModelImpl>(s1, true));
  } else {
    pre_ti_ = register_module("pre_ti", torch::nn::Linear(e, o.code_dim));
    vq_ti_ = register_module("vq_ti", VectorQuantizer(vq));
  }
  // A tokens-only copy builds its decoder parts too, so that a seed draws what a full model
  // draws after it, but does not register (keep) them.
  auto part = [&](const std::string& name, auto module) {
    if (!tokens_only) register_module(name, module);
    return module;
  };
  post_ti_ = part("post_ti", torch::nn::Linear(o.code_dim, e));
  if (o.stage == 2) {
    queries_tc_ = register_parameter("queries_tc", SmallRandom({o.TcQueries(), e}));
    pre_tc_ = register_module("pre_tc", torch::nn::Linear(e, o.code_dim));
    post_tc_ = register_module("post_tc", torch::nn::Linear(o.code_dim, e));
    vq_tc_ = register_module("vq_tc", VectorQuantizer(vq_tc));
  }
  if (o.UsesLanguage()) {
    text_ =
        register_module("text", TextEncoder(o.vocab_size, o.max_words, o.text_layers, Blocks(o)));
    enc_text_ = register_module("enc_text", torch::nn::Linear(e, e));
    dec_text_ = part("dec_text", torch::nn::Linear(e, e));
  }
  dec_in_ = part("dec_in", torch::nn::Linear(o.feature_dim, e));
  dec_pos_ = SmallRandom({o.num_patches, e});
  dec_action_pos_ = SmallRandom({n + o.TcQueries(), e});
  dec_layers_ = part("dec_layers", torch::nn::ModuleList());
  for (int64_t i = 0; i < o.decoder_blocks; ++i) dec_layers_->push_back(MakeLayer(Blocks(o)));
  dec_norm_ = part("dec_norm", torch::nn::LayerNorm(torch::nn::LayerNormOptions({e})));
  dec_out_ = part("dec_out", torch::nn::Linear(e, o.OutputDim()));
  if (tokens_only) {
    post_ti_ = nullptr, dec_text_ = nullptr, dec_in_ = nullptr, dec_norm_ = nullptr;
    dec_layers_ = nullptr, dec_out_ = nullptr, dec_pos_ = dec_action_pos_ = torch::Tensor();
    return;
  }
  dec_pos_ = register_parameter("dec_pos", dec_pos_);
  dec_action_pos_ = register_parameter("dec_action_pos", dec_action_pos_);
  if (o.residual && o.target_dim == 0) {
    torch::NoGradGuard no_grad;
    dec_out_->weight.zero_();  // starts as "no change": the copy baseline, not noise
    dec_out_->bias.zero_();
  }
}

torch::Tensor LatentActionModelImpl::Encode(const torch::Tensor& o_t, const torch::Tensor& o_tk,
                                            const torch::Tensor& queries, const torch::Tensor& text,
                                            const torch::Tensor& text_mask) {
  const int64_t b = o_t.size(0), q = queries.size(0);
  // Frames: B x 2 x P x E, with patch positions and which-frame embeddings.
  const torch::Tensor later = options_.difference_input ? o_tk - o_t : o_tk;
  torch::Tensor frames = enc_in_(torch::stack({o_t, later}, 1)) + enc_pos_;
  std::vector<torch::Tensor> parts = {frames};
  // Action queries (and the instruction) join every frame's spatial sequence.
  parts.push_back(queries.unsqueeze(0).unsqueeze(0).expand({b, 2, -1, -1}));
  torch::Tensor mask;
  if (text.defined()) {
    parts.push_back(enc_text_(text).unsqueeze(1).expand({-1, 2, -1, -1}));
    mask = torch::cat({torch::zeros({b, options_.num_patches + q}, torch::kBool), text_mask}, 1);
  }
  torch::Tensor x = torch::cat(parts, 2) + frame_emb_.view({1, 2, 1, -1});
  for (const auto& block : *enc_blocks_) x = block->as<SpatialTemporalBlock>()->forward(x, mask);
  // The queries of the later frame have seen both frames (causal temporal attention).
  return enc_norm_(x.select(1, 1).slice(1, options_.num_patches, options_.num_patches + q));
}

VqOutput LatentActionModelImpl::Stage1Tokens(const torch::Tensor& o_t, const torch::Tensor& o_tk,
                                             const torch::Tensor& words) {
  torch::Tensor text, text_mask;
  if (options_.UsesLanguage()) {
    text = text_->forward(words);
    text_mask = TextEncoder::Impl::PaddingMask(words);
  }
  return vq_ti_->forward(pre_ti_(Encode(o_t, o_tk, queries_ti_, text, text_mask)));
}

torch::Tensor LatentActionModelImpl::StageOneIds(const torch::Tensor& o_t,
                                                 const torch::Tensor& o_tk,
                                                 const torch::Tensor& words) {
  TORCH_CHECK(stage1_, "latent action model: only a frozen-TI-encoder stage 2 has stage-1 ids");
  torch::NoGradGuard frozen;
  return stage1_->Stage1Tokens(o_t, o_tk, words).indices;
}

torch::Tensor LatentActionModelImpl::Decode(const torch::Tensor& o_t, const torch::Tensor& actions,
                                            const torch::Tensor& text,
                                            const torch::Tensor& text_mask) {
  const int64_t b = o_t.size(0), p = options_.num_patches;
  std::vector<torch::Tensor> parts = {dec_in_(o_t) + dec_pos_,
                                      actions + dec_action_pos_.slice(0, 0, actions.size(1))};
  torch::Tensor mask;
  if (text.defined()) {
    parts.push_back(dec_text_(text));
    mask = torch::cat({torch::zeros({b, p + actions.size(1)}, torch::kBool), text_mask}, 1);
  }
  const torch::Tensor h = RunBatchFirst(dec_layers_, torch::cat(parts, 1), mask);
  return dec_out_(dec_norm_(h.slice(1, 0, p)));
}

LamOutput LatentActionModelImpl::forward(const torch::Tensor& o_t, const torch::Tensor& o_tk,
                                         const torch::Tensor& words, const torch::Tensor& target,
                                         const torch::Tensor& ti_ids) {
  const LamOptions& o = options_;
  TORCH_CHECK(dec_out_, "latent action model: a tokens-only stage-1 copy has no forward");
  TORCH_CHECK(!ti_ids.defined() || stage1_, "latent action model: TI ids are given only to a ",
              "stage 2 with a frozen stage-1 encoder");
  TORCH_CHECK(o_t.dim() == 3 && o_t.size(1) == o.num_patches && o_t.size(2) == o.feature_dim &&
                  o_t.sizes() == o_tk.sizes(),
              "latent action model: features ", o_t.sizes(), " and ", o_tk.sizes(), " are not B x ",
              o.num_patches, " x ", o.feature_dim);
  if (o.UsesLanguage() || (stage1_ && !ti_ids.defined())) {
    TORCH_CHECK(words.defined() && words.dim() == 2 && words.size(0) == o_t.size(0),
                "latent action model: a language-conditioned stage 1 needs B x L word ids");
  }
  torch::Tensor text, text_mask;
  if (o.UsesLanguage()) {
    text = text_->forward(words);
    text_mask = TextEncoder::Impl::PaddingMask(words);
  }
  LamOutput out;
  torch::Tensor a_tc;
  if (stage1_) {
    if (ti_ids.defined()) {
      TORCH_CHECK(
          ti_ids.dim() == 2 && ti_ids.size(0) == o_t.size(0) && ti_ids.size(1) == o.num_queries,
          "latent action model: TI ids ", ti_ids.sizes(), " are not B x N");
      out.ti = stage1_->vq_ti_->Lookup(ti_ids);
    } else {
      torch::NoGradGuard frozen;
      out.ti = stage1_->Stage1Tokens(o_t, o_tk, words);
    }
    a_tc = Encode(o_t, o_tk, queries_tc_, text, text_mask);
  } else {
    const torch::Tensor queries =
        queries_tc_.defined() ? torch::cat({queries_ti_, queries_tc_}) : queries_ti_;
    const torch::Tensor a = Encode(o_t, o_tk, queries, text, text_mask);
    const int64_t n = o.num_queries;
    out.ti = vq_ti_->forward(pre_ti_(a.slice(1, 0, n)));
    if (queries_tc_.defined()) a_tc = a.slice(1, n, n + o.TcQueries());
  }
  torch::Tensor actions = post_ti_(out.ti.quantized);
  if (a_tc.defined()) {
    out.tc = vq_tc_->forward(pre_tc_(a_tc));
    actions = torch::cat({actions, post_tc_(out.tc->quantized)}, 1);
  }
  out.prediction = Decode(o_t, actions, text, text_mask);
  if (o.residual && o.target_dim == 0) out.prediction = out.prediction + o_t;
  const torch::Tensor truth = target.defined() || o.target_dim > 0 ? target : o_tk;
  if (truth.defined()) {
    TORCH_CHECK(truth.sizes() == out.prediction.sizes(), "latent action model: target ",
                truth.sizes(), " is not ", out.prediction.sizes());
    out.recon_loss = torch::mse_loss(out.prediction, truth);
  }
  // A frozen codebook's own loss has no gradient; its commitment still keeps a shared encoder's
  // stage-1 tokens near the frozen codes. A frozen stage-1 copy gets no gradient at all.
  if (stage1_)
    out.loss = torch::zeros({}, o_t.options());
  else
    out.loss = vq_ti_->frozen() ? out.ti.commitment_loss : out.ti.loss;
  if (out.recon_loss.defined()) out.loss = out.loss + out.recon_loss;
  if (out.tc) out.loss = out.loss + out.tc->loss;
  return out;
}

void LatentActionModelImpl::CopyMatchingFrom(const LatentActionModelImpl& src) {
  torch::NoGradGuard no_grad;
  CopyTensors(src.named_parameters(), named_parameters());
  CopyTensors(src.named_buffers(), named_buffers());
  // Other TC sizes than stage 1's change the action positions' rows: the rows both have carry.
  const torch::Tensor &to = dec_action_pos_, &from = src.dec_action_pos_;
  if (to.defined() && from.defined() && to.sizes() != from.sizes() && to.size(1) == from.size(1)) {
    const int64_t rows = std::min(to.size(0), from.size(0));
    dec_action_pos_.slice(0, 0, rows).copy_(from.slice(0, 0, rows));
  }
  if (stage1_ && src.options().stage == 1) stage1_->CopyMatchingFrom(src);
}

void LatentActionModelImpl::CopyFrozenFrom(const LatentActionModelImpl& src) {
  TORCH_CHECK(stage1_ && src.options().stage == 1,
              "latent action model: only a frozen-TI-encoder stage 2 copies its frozen parts");
  torch::NoGradGuard no_grad;
  stage1_->CopyMatchingFrom(src);
  CopyTensors(src.post_ti_->named_parameters(), post_ti_->named_parameters());
}

void LatentActionModelImpl::FreezeStage1() {
  for (auto& p : post_ti_->parameters()) p.set_requires_grad(false);
  if (stage1_) {
    for (auto& p : stage1_->parameters()) p.set_requires_grad(false);
    stage1_->vq_ti_->SetFrozen(true);
    stage1_->eval();
    return;
  }
  queries_ti_.set_requires_grad(false);
  for (auto& p : pre_ti_->parameters()) p.set_requires_grad(false);
  vq_ti_->SetFrozen(true);
}

void LatentActionModelImpl::train(bool on) {
  torch::nn::Module::train(on);
  if (stage1_) stage1_->eval();
}

std::vector<torch::Tensor> LatentActionModelImpl::TrainableParameters() {
  std::vector<torch::Tensor> out;
  for (auto& p : parameters())
    if (p.requires_grad()) out.push_back(p);
  return out;
}

LatentActionModel MakeStage2(const LatentActionModel& stage1, bool frozen_ti_encoder, bool fresh,
                             int64_t tc_queries, int64_t tc_codes) {
  if (fresh && !frozen_ti_encoder)
    throw core::ConfigError("latent action model", "fresh", "1",
                            "a fresh stage 2 needs the frozen TI encoder");
  LamOptions o = stage1->options();
  o.stage = 2;
  o.frozen_ti_encoder = frozen_ti_encoder;
  o.tc_queries = tc_queries, o.tc_codes = tc_codes;
  LatentActionModel stage2(o);
  if (fresh)
    stage2->CopyFrozenFrom(*stage1);
  else
    stage2->CopyMatchingFrom(*stage1);
  stage2->FreezeStage1();
  return stage2;
}

void SaveLam(const LatentActionModel& model, const std::string& path) {
  torch::serialize::OutputArchive archive;
  model->save(archive);
  archive.write(kOptionsKey, PackOptions(model->options()));
  archive.save_to(path);
}

LatentActionModel LoadLam(const std::string& path) {
  torch::serialize::InputArchive archive;
  torch::Tensor packed;
  try {
    archive.load_from(path);
  } catch (const c10::Error& e) {
    throw core::RuntimeError(path +
                             ": cannot read a latent action model: " + e.what_without_backtrace());
  }
  if (!archive.try_read(kOptionsKey, packed) ||
      (packed.numel() > PackOptions({}).numel() || packed.numel() < 18))
    throw core::RuntimeError(path + ": not a latent action model saved by anyact");
  LatentActionModel model(UnpackOptions(packed));
  model->load(archive);
  if (model->options().stage == 2) model->FreezeStage1();
  return model;
}

}  // namespace anyact::learning::lam
