#pragma once
// The generalist policy (UniVLA section III-B, at this project's scale): a transformer over
// [visual tokens (frozen backbone features, projected); instruction words; the previous step's 4
// latent tokens as history] that decodes the next 4 latent tokens autoregressively. It also
// exports the hidden states the embodiment decoders attend to: one per action token and one per
// visual patch. Include only where libtorch is wanted (policy_server's model host, training).
//
//   LatentPolicy policy(PolicyOptions{.vocab_size = words.size()});
//   PolicyOutput out = policy->Generate(features, words, history, {.temperature = 0});

#include <cstdint>

#include <torch/torch.h>

namespace anyact::learning::policy {

struct PolicyOptions {
  int64_t feature_dim = 64;  // D of the backbone's patch features
  int64_t num_patches = 64;  // P
  int64_t vocab_size = 0;    // word tokenizer's size
  int64_t max_words = 32;
  int64_t dim = 64;  // d: width of the transformer and of the exported embeddings
  int64_t layers = 2;
  int64_t heads = 4;
  int64_t ff_dim = 128;
  int64_t num_tokens = 4;  // latent tokens per step
  int64_t num_codes = 16;  // the latent codebook's size
  void Validate() const;   // throws core::ConfigError naming the key and value
};

// The history slot of an observation without history (the first step of an episode).
inline constexpr int64_t kNoHistory = -1;

struct SampleParams {
  double temperature = 0.75;  // 0: greedy
  double top_p = 0.9;
};

struct PolicyOutput {
  torch::Tensor tokens;             // B x N int64
  torch::Tensor action_embeddings;  // B x N x d
  torch::Tensor visual_embeddings;  // B x P x d
};

class LatentPolicyImpl : public torch::nn::Module {
 public:
  explicit LatentPolicyImpl(const PolicyOptions& options);
  // Teacher-forced logits B x N x codes for `targets` (B x N): position j sees the prefix and
  // targets < j. history: B x N, kNoHistory where absent.
  torch::Tensor Logits(const torch::Tensor& features, const torch::Tensor& words,
                       const torch::Tensor& history, const torch::Tensor& targets);
  // Autoregressive decoding, without gradient; `generators` seed the sampling per row (one
  // generator per row keeps a row's draws independent of the batch it was served in).
  PolicyOutput Generate(const torch::Tensor& features, const torch::Tensor& words,
                        const torch::Tensor& history, const SampleParams& sample,
                        std::vector<torch::Generator>* generators = nullptr);
  // The states Generate exports once it has chosen `tokens` (B x N), with gradient: how decoders
  // train through the policy. Generate's embeddings equal Export(..., Generate(...).tokens).
  // With `logits`, also Logits(..., tokens) from the same pass (joint training's token loss).
  PolicyOutput Export(const torch::Tensor& features, const torch::Tensor& words,
                      const torch::Tensor& history, const torch::Tensor& tokens,
                      torch::Tensor* logits = nullptr);
  // Direct BC's trunk: the token head always answers code 0, at any temperature, so the exported
  // states depend on the observation alone and training sees what serving sees.
  void PinTokensToZero();
  const PolicyOptions& options() const { return options_; }

 private:
  // Hidden states B x (P + W + 2N) x d for the given action-position inputs (B x N).
  torch::Tensor Hidden(const torch::Tensor& features, const torch::Tensor& words,
                       const torch::Tensor& history, const torch::Tensor& action_inputs);

  // Position j of the action sequence reads token j - 1 (the begin token at j = 0).
  torch::Tensor ActionInputs(const torch::Tensor& tokens) const;

  PolicyOptions options_;
  torch::nn::Linear visual_proj_{nullptr};
  torch::nn::Embedding word_embed_{nullptr}, history_embed_{nullptr}, action_embed_{nullptr};
  torch::Tensor position_;  // (P + W + 2N) x d
  torch::nn::ModuleList layers_{nullptr};
  torch::nn::LayerNorm norm_{nullptr};
  torch::nn::Linear head_{nullptr};
  torch::Tensor mask_;  // additive attention mask: the prefix never sees action positions
};
TORCH_MODULE(LatentPolicy);

// Parameters and options in one file; Load throws core::RuntimeError naming the path.
void SavePolicy(LatentPolicy& policy, const std::string& path);
LatentPolicy LoadPolicy(const std::string& path);

}  // namespace anyact::learning::policy
