#pragma once
// Vector quantisation of latent action tokens (VQ-VAE, as UniVLA's LAM): nearest code by L2,
// straight-through gradient, codebook loss + 0.25 commitment, and restarts of dead codes.
//
//   VectorQuantizer vq(VectorQuantizerOptions{.num_codes = 16, .code_dim = 128});
//   VqOutput out = vq->forward(z);         // z: (..., 128)
//   loss = recon + out.loss;               // gradients reach z through out.quantized
//   vq->Perplexity(out.indices);

#include <cstdint>

#include <torch/torch.h>

#include "learning/lam/code_usage.h"

namespace anyact::learning::lam {

struct VectorQuantizerOptions {
  int64_t num_codes = 16;  // K, the paper's |C|
  int64_t code_dim = 128;  // D
  double commitment = 0.25;
  // A code chosen by no token in this many consecutive training batches is re-initialised from a
  // random encoder output of the batch (0 disables restarts).
  int64_t dead_after_batches = 50;
  // The first training batch sets the codebook to random encoder outputs, so no code starts far
  // from the data (a common cause of early collapse onto one code).
  bool init_from_data = true;
  void Validate() const;  // throws core::ConfigError naming the key and value
};

struct VqOutput {
  torch::Tensor quantized;        // same shape as z; value = codes, gradient flows to z unchanged
  torch::Tensor indices;          // z's shape without the last dim, int64
  torch::Tensor codebook_loss;    // ||sg[z] - e||^2: moves codes towards the encoder outputs
  torch::Tensor commitment_loss;  // commitment * ||z - sg[e]||^2: keeps the encoder near codes
  torch::Tensor loss;             // codebook_loss + commitment_loss
};

class VectorQuantizerImpl : public torch::nn::Module {
 public:
  explicit VectorQuantizerImpl(const VectorQuantizerOptions& options = {});

  // In training mode (and not frozen) also counts usage and restarts dead codes, after the
  // batch has been quantised with the codebook as it was; the first such batch initialises the
  // codebook when init_from_data.
  VqOutput forward(const torch::Tensor& z);

  // The codes of known ids (any shape, values in 0..K-1): what forward yields as `quantized` for
  // inputs that quantise to them. No losses (zeros) and no bookkeeping; for a frozen codebook
  // whose ids were computed once (a stage-2 model's cached stage-1 tokens).
  VqOutput Lookup(const torch::Tensor& indices) const;

  // Replaces the codes whose idle count reached dead_after_batches with rows of z (N x D) drawn
  // by torch's generator; returns how many were replaced. Used codes are untouched.
  int64_t RestartDeadCodes(const torch::Tensor& z_flat);

  // Frozen: no gradient into the codebook, no usage bookkeeping and no restarts (stage 2 keeps
  // the stage-1 codebook bit-identical).
  void SetFrozen(bool frozen);
  bool frozen() const { return frozen_; }

  // exp(entropy) of the code histogram of indices: K for a uniform assignment, 1 for collapse.
  double Perplexity(const torch::Tensor& indices) const;
  // Tokens per code since the last ResetUsage (training batches only).
  torch::Tensor usage() const { return usage_; }
  int64_t CodesInUse() const;
  void ResetUsage();

  const VectorQuantizerOptions& options() const { return options_; }
  torch::Tensor codebook() const { return codebook_; }  // K x D parameter
  torch::Tensor idle_batches() const { return idle_batches_; }

 private:
  VectorQuantizerOptions options_;
  bool frozen_ = false;
  torch::Tensor codebook_;      // K x D
  torch::Tensor usage_;         // K, int64 buffer
  torch::Tensor idle_batches_;  // K, int64 buffer: training batches since each code was last used
  torch::Tensor initialized_;   // scalar int64 buffer: 1 once the codebook holds data
};
TORCH_MODULE(VectorQuantizer);

// The usage of indices (any shape, ids in 0..num_codes-1).
CodeUsage UsageOf(const torch::Tensor& indices, int64_t num_codes);

}  // namespace anyact::learning::lam
