#pragma once
// An embodiment's action decoder (UniVLA section III-C, at this project's scale): attention
// pooling of the policy's visual embeddings gives a query that attends over the 4 latent-action
// embeddings; a linear layer maps the result to the robot's chunk. Continuous robots get tanh
// outputs in [-1, 1] (L1 loss in training); discrete ones logits per step and class
// (cross-entropy). Include only where libtorch is wanted.

#include <cstdint>
#include <string>

#include <torch/torch.h>

namespace anyact::learning::decoders {

struct DecoderOptions {
  int64_t embed_dim = 64;  // d of the policy's embeddings
  int64_t heads = 4;
  int64_t hidden = 128;
  int64_t chunk_size = 12;
  int64_t action_dim = 7;      // continuous: values per step; discrete: 1
  int64_t num_classes = 0;     // discrete: classes per step; 0 for continuous actions
  int64_t proprio_dim = 0;     // > 0: the head also reads the robot's proprioception (z-scored)
  int64_t axis_angle_at = -1;  // the spec's proprio_axis_angle_at (proprio_features.h)
  // > 0: also a linear read-out of all P visual embeddings together (where things are, which a
  // single pooling query averages away at this scale); 0: attention pooling only.
  int64_t num_visual = 0;
  void Validate() const;  // throws core::ConfigError naming the key and value
  bool discrete() const { return num_classes > 0; }
};

class LatentDecoderImpl : public torch::nn::Module {
 public:
  explicit LatentDecoderImpl(const DecoderOptions& options);
  // visual: B x P x d, actions: B x N x d, proprio: B x proprio_dim (when the decoder reads it).
  // Continuous: B x chunk x action_dim in [-1, 1]; discrete: logits B x chunk x classes.
  torch::Tensor forward(const torch::Tensor& visual, const torch::Tensor& actions,
                        const torch::Tensor& proprio = {});
  const DecoderOptions& options() const { return options_; }
  // Continuous robots: the action values that -1 and +1 stand for, per dimension (training sets
  // the 1st and 99th percentiles of its demos; a new decoder has -1 and +1).
  void SetActionRange(const torch::Tensor& low, const torch::Tensor& high);
  const torch::Tensor& action_low() const { return action_low_; }
  const torch::Tensor& action_high() const { return action_high_; }
  // The mean and spread of ProprioFeatures over the training demos (z-scoring in forward).
  void SetProprioStats(const torch::Tensor& mean, const torch::Tensor& std);

 private:
  DecoderOptions options_;
  torch::Tensor pool_query_;  // 1 x d
  torch::nn::MultiheadAttention visual_pool_{nullptr}, action_attend_{nullptr};
  torch::nn::LayerNorm norm_{nullptr};
  torch::nn::Linear spatial_{nullptr};
  torch::nn::Sequential head_{nullptr};
  torch::Tensor action_low_, action_high_;    // action_dim each
  torch::Tensor proprio_mean_, proprio_std_;  // proprio_dim each
};
TORCH_MODULE(LatentDecoder);

void SaveDecoder(LatentDecoder& decoder, const std::string& path);
// Throws core::RuntimeError naming the path.
LatentDecoder LoadDecoder(const std::string& path);

}  // namespace anyact::learning::decoders
