#include "learning/decoders/latent_decoder.h"

#include <vector>

#include "core/error.h"
#include "learning/decoders/proprio_features.h"

namespace anyact::learning::decoders {
namespace {

constexpr char kOptionsKey[] = "anyact_decoder_options";

void Require(bool ok, const char* key, int64_t value, const char* why) {
  if (!ok) throw core::ConfigError("decoder", key, std::to_string(value), why);
}

}  // namespace

void DecoderOptions::Validate() const {
  Require(embed_dim > 0 && embed_dim % heads == 0, "embed_dim", embed_dim,
          "must be a positive multiple of heads");
  Require(hidden > 0, "hidden", hidden, "must be positive");
  Require(chunk_size > 0, "chunk_size", chunk_size, "must be positive");
  Require(action_dim > 0, "action_dim", action_dim, "must be positive");
  Require(num_classes >= 0, "num_classes", num_classes, "must not be negative");
  Require(proprio_dim >= 0, "proprio_dim", proprio_dim, "must not be negative");
  Require(num_visual >= 0, "num_visual", num_visual, "must not be negative");
  Require(axis_angle_at < 0 || axis_angle_at + 3 <= proprio_dim, "axis_angle_at", axis_angle_at,
          "a triple must fit in proprio_dim");
  Require(num_classes == 0 || action_dim == 1, "action_dim", action_dim,
          "a discrete decoder predicts one action id per step");
}

LatentDecoderImpl::LatentDecoderImpl(const DecoderOptions& options) : options_(options) {
  options_.Validate();
  const auto& o = options_;
  pool_query_ = register_parameter("pool_query", torch::randn({1, o.embed_dim}) * 0.02);
  visual_pool_ = register_module(
      "visual_pool",
      torch::nn::MultiheadAttention(torch::nn::MultiheadAttentionOptions(o.embed_dim, o.heads)));
  action_attend_ = register_module(
      "action_attend",
      torch::nn::MultiheadAttention(torch::nn::MultiheadAttentionOptions(o.embed_dim, o.heads)));
  norm_ = register_module("norm", torch::nn::LayerNorm(torch::nn::LayerNormOptions({o.embed_dim})));
  if (o.num_visual > 0)
    spatial_ =
        register_module("spatial", torch::nn::Linear(o.num_visual * o.embed_dim, o.embed_dim));
  const int64_t out = o.chunk_size * (o.discrete() ? o.num_classes : o.action_dim);
  head_ = register_module(
      "head", torch::nn::Sequential(
                  torch::nn::Linear(o.embed_dim + ProprioFeatureDim(o.proprio_dim, o.axis_angle_at),
                                    o.hidden),
                  torch::nn::GELU(), torch::nn::Linear(o.hidden, out)));
  action_low_ = register_buffer("action_low", -torch::ones({o.action_dim}));
  action_high_ = register_buffer("action_high", torch::ones({o.action_dim}));
  if (o.proprio_dim > 0) {
    const int64_t n = ProprioFeatureDim(o.proprio_dim, o.axis_angle_at);
    proprio_mean_ = register_buffer("proprio_mean", torch::zeros({n}));
    proprio_std_ = register_buffer("proprio_std", torch::ones({n}));
  }
}

void LatentDecoderImpl::SetProprioStats(const torch::Tensor& mean, const torch::Tensor& std) {
  torch::NoGradGuard no_grad;
  proprio_mean_.copy_(mean.to(torch::kFloat).view({proprio_mean_.numel()}));
  proprio_std_.copy_(std.to(torch::kFloat).clamp_min(1e-4).view({proprio_std_.numel()}));
}

void LatentDecoderImpl::SetActionRange(const torch::Tensor& low, const torch::Tensor& high) {
  torch::NoGradGuard no_grad;
  action_low_.copy_(low.to(torch::kFloat).view({options_.action_dim}));
  action_high_.copy_(high.to(torch::kFloat).view({options_.action_dim}));
}

torch::Tensor LatentDecoderImpl::forward(const torch::Tensor& visual, const torch::Tensor& actions,
                                         const torch::Tensor& proprio) {
  const auto& o = options_;
  const int64_t b = visual.size(0);
  // MultiheadAttention in libtorch 1.13 is sequence-first: L x B x d.
  const torch::Tensor v = visual.transpose(0, 1), a = actions.transpose(0, 1);
  const torch::Tensor q = pool_query_.unsqueeze(1).expand({1, b, o.embed_dim});
  const torch::Tensor pooled = std::get<0>(visual_pool_(q, v, v));           // 1 x B x d
  const torch::Tensor attended = std::get<0>(action_attend_(pooled, a, a));  // 1 x B x d
  torch::Tensor x = (pooled + attended).squeeze(0);
  if (o.num_visual > 0) {
    if (visual.size(1) != o.num_visual)
      throw core::ConfigError(
          "decoder", "num_visual", std::to_string(o.num_visual),
          "the reply has " + std::to_string(visual.size(1)) + " visual embeddings");
    x = x + spatial_(visual.flatten(1));
  }
  x = norm_(x);
  if (o.proprio_dim > 0) {
    if (!proprio.defined() || proprio.dim() != 2 || proprio.size(1) != o.proprio_dim)
      throw core::ConfigError(
          "decoder", "proprio_dim", std::to_string(o.proprio_dim),
          "the decoder reads proprioception of this size; the input has " +
              (proprio.defined() ? std::to_string(proprio.numel() / b) : "none"));
    x = torch::cat({x, (ProprioFeatures(proprio, o.axis_angle_at) - proprio_mean_) / proprio_std_},
                   1);
  }
  const torch::Tensor y = head_->forward<torch::Tensor>(x);
  if (o.discrete()) return y.view({b, o.chunk_size, o.num_classes});
  return torch::tanh(y).view({b, o.chunk_size, o.action_dim});
}

void SaveDecoder(LatentDecoder& decoder, const std::string& path) {
  const auto& o = decoder->options();
  torch::serialize::OutputArchive archive;
  decoder->save(archive);
  archive.write(kOptionsKey, torch::tensor(std::vector<int64_t>{
                                 o.embed_dim, o.heads, o.hidden, o.chunk_size, o.action_dim,
                                 o.num_classes, o.proprio_dim, o.num_visual, o.axis_angle_at}));
  archive.save_to(path);
}

LatentDecoder LoadDecoder(const std::string& path) {
  torch::serialize::InputArchive archive;
  try {
    archive.load_from(path);
  } catch (const c10::Error& e) {
    throw core::RuntimeError(path + ": cannot read a decoder: " + e.what_without_backtrace());
  }
  torch::Tensor packed;
  // Older files have fewer values: 6 before proprioception, 7 before the spatial read-out, 8
  // before the axis-angle position.
  if (!archive.try_read(kOptionsKey, packed) || packed.numel() < 6 || packed.numel() > 9)
    throw core::RuntimeError(path + ": not a decoder saved by anyact");
  const auto v = packed.accessor<int64_t, 1>();
  DecoderOptions o;
  o.embed_dim = v[0], o.heads = v[1], o.hidden = v[2], o.chunk_size = v[3], o.action_dim = v[4];
  o.num_classes = v[5];
  o.proprio_dim = packed.numel() > 6 ? v[6] : 0;
  o.num_visual = packed.numel() > 7 ? v[7] : 0;
  o.axis_angle_at = packed.numel() > 8 ? v[8] : -1;
  LatentDecoder decoder(o);
  decoder->load(archive);
  decoder->eval();
  return decoder;
}

}  // namespace anyact::learning::decoders
