#include "learning/policy/latent_policy.h"

#include <string>
#include <vector>

#include "core/error.h"

namespace anyact::learning::policy {
namespace {

constexpr char kOptionsKey[] = "anyact_policy_options";

void Require(bool ok, const char* key, int64_t value, const char* why) {
  if (!ok) throw core::ConfigError("policy", key, std::to_string(value), why);
}

torch::Tensor PackOptions(const PolicyOptions& o) {
  return torch::tensor(std::vector<int64_t>{o.feature_dim, o.num_patches, o.vocab_size, o.max_words,
                                            o.dim, o.layers, o.heads, o.ff_dim, o.num_tokens,
                                            o.num_codes});
}

PolicyOptions UnpackOptions(const torch::Tensor& t) {
  const auto v = t.accessor<int64_t, 1>();
  PolicyOptions o;
  o.feature_dim = v[0], o.num_patches = v[1], o.vocab_size = v[2], o.max_words = v[3];
  o.dim = v[4], o.layers = v[5], o.heads = v[6], o.ff_dim = v[7], o.num_tokens = v[8];
  o.num_codes = v[9];
  return o;
}

// Keeps the smallest set of codes whose probability reaches top_p, then draws one.
int64_t SampleTopP(torch::Tensor probs, double top_p, torch::Generator* gen) {
  auto [sorted, order] = probs.sort(/*dim=*/-1, /*descending=*/true);
  const torch::Tensor cum = sorted.cumsum(-1);
  // A code is kept while the mass before it is below top_p (the first is always kept).
  const torch::Tensor keep = (cum - sorted).lt(top_p);
  sorted = sorted * keep.to(sorted.dtype());
  const torch::Tensor pick =
      gen ? torch::multinomial(sorted, 1, false, *gen) : torch::multinomial(sorted, 1, false);
  return order[pick.item<int64_t>()].item<int64_t>();
}

}  // namespace

void PolicyOptions::Validate() const {
  Require(feature_dim > 0, "feature_dim", feature_dim, "must be positive");
  Require(num_patches > 0, "num_patches", num_patches, "must be positive");
  Require(vocab_size > 3, "vocab_size", vocab_size, "needs the tokenizer's words");
  Require(max_words > 0, "max_words", max_words, "must be positive");
  Require(dim > 0 && dim % heads == 0, "dim", dim, "must be a positive multiple of heads");
  Require(layers > 0, "layers", layers, "must be positive");
  Require(num_tokens > 0, "num_tokens", num_tokens, "must be positive");
  Require(num_codes > 1 && num_codes <= 256, "num_codes", num_codes, "must be in 2..256");
}

LatentPolicyImpl::LatentPolicyImpl(const PolicyOptions& options) : options_(options) {
  options_.Validate();
  const auto& o = options_;
  visual_proj_ = register_module("visual_proj", torch::nn::Linear(o.feature_dim, o.dim));
  word_embed_ = register_module("word_embed", torch::nn::Embedding(o.vocab_size, o.dim));
  history_embed_ = register_module("history_embed", torch::nn::Embedding(o.num_codes + 1, o.dim));
  // Index num_codes is the begin token of the action sequence.
  action_embed_ = register_module("action_embed", torch::nn::Embedding(o.num_codes + 1, o.dim));
  const int64_t prefix = o.num_patches + o.max_words + o.num_tokens;
  const int64_t length = prefix + o.num_tokens;
  position_ = register_parameter("position", torch::randn({length, o.dim}) * 0.02);
  layers_ = register_module("layers", torch::nn::ModuleList());
  for (int64_t i = 0; i < o.layers; ++i) {
    layers_->push_back(
        torch::nn::TransformerEncoderLayer(torch::nn::TransformerEncoderLayerOptions(o.dim, o.heads)
                                               .dim_feedforward(o.ff_dim)
                                               .dropout(0.0)));
  }
  norm_ = register_module("norm", torch::nn::LayerNorm(torch::nn::LayerNormOptions({o.dim})));
  head_ = register_module("head", torch::nn::Linear(o.dim, o.num_codes));
  // Prefix positions see the prefix only; action position j sees the prefix and actions <= j.
  torch::Tensor allowed = torch::zeros({length, length}, torch::kBool);
  allowed.index_put_({torch::indexing::Slice(), torch::indexing::Slice(0, prefix)}, true);
  allowed.index_put_({torch::indexing::Slice(prefix), torch::indexing::Slice(prefix)},
                     torch::tril(torch::ones({o.num_tokens, o.num_tokens}, torch::kBool)));
  mask_ = register_buffer(
      "mask", torch::zeros({length, length})
                  .masked_fill(allowed.logical_not(), -std::numeric_limits<float>::infinity()));
}

torch::Tensor LatentPolicyImpl::ActionInputs(const torch::Tensor& tokens) const {
  const int64_t n = options_.num_tokens;
  const torch::Tensor begin = torch::full({tokens.size(0), 1}, options_.num_codes, torch::kLong);
  return torch::cat({begin, tokens.slice(1, 0, n - 1)}, 1);
}

torch::Tensor LatentPolicyImpl::Hidden(const torch::Tensor& features, const torch::Tensor& words,
                                       const torch::Tensor& history,
                                       const torch::Tensor& action_inputs) {
  const auto& o = options_;
  const int64_t b = features.size(0);
  torch::Tensor w = words;
  if (w.size(1) != o.max_words) w = torch::constant_pad_nd(w, {0, o.max_words - w.size(1)}, 0);
  const torch::Tensor x = torch::cat({visual_proj_(features), word_embed_(w),
                                      history_embed_(history + 1), action_embed_(action_inputs)},
                                     1) +
                          position_.unsqueeze(0);
  // Padding words are hidden from every query; visual, history and action keys never are.
  torch::Tensor pad = torch::zeros({b, x.size(1)}, torch::kBool);
  pad.index_put_({torch::indexing::Slice(),
                  torch::indexing::Slice(o.num_patches, o.num_patches + o.max_words)},
                 w.eq(0));
  torch::Tensor h = x.transpose(0, 1);
  for (const auto& layer : *layers_)
    h = layer->as<torch::nn::TransformerEncoderLayer>()->forward(h, mask_, pad);
  return norm_(h.transpose(0, 1));
}

torch::Tensor LatentPolicyImpl::Logits(const torch::Tensor& features, const torch::Tensor& words,
                                       const torch::Tensor& history, const torch::Tensor& targets) {
  const torch::Tensor h = Hidden(features, words, history, ActionInputs(targets));
  return head_(h.slice(1, h.size(1) - options_.num_tokens));
}

PolicyOutput LatentPolicyImpl::Generate(const torch::Tensor& features, const torch::Tensor& words,
                                        const torch::Tensor& history, const SampleParams& sample,
                                        std::vector<torch::Generator>* generators) {
  torch::NoGradGuard no_grad;
  const auto& o = options_;
  const int64_t b = features.size(0), n = o.num_tokens;
  torch::Tensor inputs = torch::full({b, n}, o.num_codes, torch::kLong);
  torch::Tensor tokens = torch::zeros({b, n}, torch::kLong);
  torch::Tensor h;
  for (int64_t j = 0; j < n; ++j) {
    h = Hidden(features, words, history, inputs);
    const torch::Tensor logits = head_(h.select(1, h.size(1) - n + j));  // B x codes
    for (int64_t i = 0; i < b; ++i) {
      int64_t code;
      if (sample.temperature <= 0) {
        code = logits[i].argmax().item<int64_t>();
      } else {
        const torch::Tensor probs = torch::softmax(logits[i] / sample.temperature, -1);
        code = SampleTopP(probs, sample.top_p, generators ? &(*generators)[i] : nullptr);
      }
      tokens[i][j] = code;
      if (j + 1 < n) inputs[i][j + 1] = code;
    }
  }
  // The exported states are those of the final pass, which saw every chosen token.
  return {tokens, h.slice(1, h.size(1) - n), h.slice(1, 0, o.num_patches)};
}

PolicyOutput LatentPolicyImpl::Export(const torch::Tensor& features, const torch::Tensor& words,
                                      const torch::Tensor& history, const torch::Tensor& tokens,
                                      torch::Tensor* logits) {
  const torch::Tensor h = Hidden(features, words, history, ActionInputs(tokens));
  const torch::Tensor actions = h.slice(1, h.size(1) - options_.num_tokens);
  if (logits) *logits = head_(actions);
  return {tokens, actions, h.slice(1, 0, options_.num_patches)};
}

void LatentPolicyImpl::PinTokensToZero() {
  torch::NoGradGuard no_grad;
  head_->weight.zero_();
  head_->bias.zero_();
  head_->bias[0] = 50.0;  // e^-50 at temperature 1: no other code is ever drawn
  head_->weight.set_requires_grad(false);
  head_->bias.set_requires_grad(false);
}

void SavePolicy(LatentPolicy& policy, const std::string& path) {
  torch::serialize::OutputArchive archive;
  policy->save(archive);
  archive.write(kOptionsKey, PackOptions(policy->options()));
  archive.save_to(path);
}

LatentPolicy LoadPolicy(const std::string& path) {
  torch::serialize::InputArchive archive;
  try {
    archive.load_from(path);
  } catch (const c10::Error& e) {
    throw core::RuntimeError(path + ": cannot read a policy: " + e.what_without_backtrace());
  }
  torch::Tensor packed;
  if (!archive.try_read(kOptionsKey, packed) || packed.numel() != PackOptions({}).numel())
    throw core::RuntimeError(path + ": not a policy saved by anyact");
  LatentPolicy policy(UnpackOptions(packed));
  policy->load(archive);
  policy->eval();
  return policy;
}

}  // namespace anyact::learning::policy
