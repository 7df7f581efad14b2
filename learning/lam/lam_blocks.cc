#include "learning/lam/lam_blocks.h"

#include <limits>

namespace anyact::learning::lam {

torch::nn::TransformerEncoderLayer MakeLayer(const BlockOptions& o) {
  return torch::nn::TransformerEncoderLayer(
      torch::nn::TransformerEncoderLayerOptions(o.dim, o.heads)
          .dim_feedforward(o.ff_dim)
          .dropout(o.dropout)
          .activation(torch::kGELU));
}

torch::Tensor RunBatchFirst(torch::nn::ModuleList& layers, const torch::Tensor& x,
                            const torch::Tensor& key_padding_mask) {
  torch::Tensor h = x.transpose(0, 1);  // S x B x E
  for (const auto& layer : *layers)
    h = layer->as<torch::nn::TransformerEncoderLayer>()->forward(h, {}, key_padding_mask);
  return h.transpose(0, 1);
}

SpatialTemporalBlockImpl::SpatialTemporalBlockImpl(const BlockOptions& o) {
  spatial_ = register_module("spatial", MakeLayer(o));
  temporal_ = register_module("temporal", MakeLayer(o));
}

torch::Tensor SpatialTemporalBlockImpl::forward(const torch::Tensor& x,
                                                const torch::Tensor& key_padding_mask) {
  const int64_t b = x.size(0), t = x.size(1), s = x.size(2), e = x.size(3);
  // Spatial: every frame is one sequence of S tokens.
  torch::Tensor h = x.reshape({b * t, s, e}).transpose(0, 1);
  torch::Tensor mask;
  if (key_padding_mask.defined())
    mask = key_padding_mask.unsqueeze(1).expand({b, t, s}).reshape({b * t, s});
  h = spatial_->forward(h, {}, mask);           // S x BT x E
  h = h.transpose(0, 1).reshape({b, t, s, e});  // B x T x S x E
  // Temporal: every position is one sequence of T tokens, causally masked.
  h = h.permute({1, 0, 2, 3}).reshape({t, b * s, e});  // T x BS x E
  const torch::Tensor causal = torch::full({t, t}, -std::numeric_limits<float>::infinity()).triu(1);
  h = temporal_->forward(h, causal);
  return h.reshape({t, b, s, e}).permute({1, 0, 2, 3}).contiguous();
}

TextEncoderImpl::TextEncoderImpl(int64_t vocab_size, int64_t max_words, int64_t layers,
                                 const BlockOptions& o) {
  embed_ = register_module(
      "embed", torch::nn::Embedding(torch::nn::EmbeddingOptions(vocab_size, o.dim).padding_idx(0)));
  position_ = register_parameter("position", torch::randn({max_words, o.dim}) * 0.02);
  layers_ = register_module("layers", torch::nn::ModuleList());
  for (int64_t i = 0; i < layers; ++i) layers_->push_back(MakeLayer(o));
  norm_ = register_module("norm", torch::nn::LayerNorm(torch::nn::LayerNormOptions({o.dim})));
}

torch::Tensor TextEncoderImpl::forward(const torch::Tensor& words) {
  TORCH_CHECK(words.dim() == 2 && words.size(1) <= position_.size(0), "text encoder: words ",
              words.sizes(), " longer than max_words ", position_.size(0));
  torch::Tensor h = embed_(words) + position_.slice(0, 0, words.size(1)).unsqueeze(0);
  return norm_(RunBatchFirst(layers_, h, PaddingMask(words)));
}

int64_t CountParameters(const torch::nn::Module& m, bool trainable_only) {
  int64_t n = 0;
  for (const auto& p : m.parameters())
    if (!trainable_only || p.requires_grad()) n += p.numel();
  return n;
}

}  // namespace anyact::learning::lam
