#pragma once
// Building blocks of the latent action model: the spatial-temporal transformer block of its
// encoder (spatial attention within a frame, causal temporal attention across frames, as
// Phenaki/Genie) and the small learned text encoder of its stage 1.

#include <cstdint>

#include <torch/torch.h>

namespace anyact::learning::lam {

struct BlockOptions {
  int64_t dim = 128;
  int64_t heads = 4;
  int64_t ff_dim = 256;
  double dropout = 0.0;
};

// x: B x T x S x E. Spatial attention over the S tokens of each frame (key_padding_mask: B x S,
// true = ignore), then attention over the T frames at each position, frame t seeing frames <= t.
class SpatialTemporalBlockImpl : public torch::nn::Module {
 public:
  explicit SpatialTemporalBlockImpl(const BlockOptions& o);
  torch::Tensor forward(const torch::Tensor& x, const torch::Tensor& key_padding_mask = {});

 private:
  torch::nn::TransformerEncoderLayer spatial_{nullptr}, temporal_{nullptr};
};
TORCH_MODULE(SpatialTemporalBlock);

// Runs a stack of encoder layers on batch-first x (B x S x E); libtorch 1.13's layers are
// sequence-first.
torch::Tensor RunBatchFirst(torch::nn::ModuleList& layers, const torch::Tensor& x,
                            const torch::Tensor& key_padding_mask = {});
torch::nn::TransformerEncoderLayer MakeLayer(const BlockOptions& o);

// Word ids (B x L, 0 = padding) -> B x L x E contextual embeddings.
class TextEncoderImpl : public torch::nn::Module {
 public:
  TextEncoderImpl(int64_t vocab_size, int64_t max_words, int64_t layers, const BlockOptions& o);
  torch::Tensor forward(const torch::Tensor& words);
  static torch::Tensor PaddingMask(const torch::Tensor& words) { return words.eq(0); }

 private:
  torch::nn::Embedding embed_{nullptr};
  torch::Tensor position_;  // L x E
  torch::nn::ModuleList layers_{nullptr};
  torch::nn::LayerNorm norm_{nullptr};
};
TORCH_MODULE(TextEncoder);

// Parameters in a module (all, or only those that require a gradient).
int64_t CountParameters(const torch::nn::Module& m, bool trainable_only = false);

}  // namespace anyact::learning::lam
