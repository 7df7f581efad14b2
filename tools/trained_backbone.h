#pragma once
// --train-backbone of `train policy` and `train bc`: the patch encoder learns with the model on
// top of it, from each step's frame with DrQ's random shifts in training (none in validation).
// Without it (the default) the backbone stays frozen and batches carry cached features.
// Includes libtorch: for those verbs only.

#include <cstdint>
#include <string>
#include <vector>

#include <torch/torch.h>

#include "learning/lam/patch_backbone.h"
#include "learning/policy/step_data.h"

namespace anyact::tools {

class TrainedBackbone {
 public:
  TrainedBackbone() = default;  // off: Features returns the batch's cached features
  // Starts from a backbone saved by SavePatchEncoder (a LAM's, a models folder's or a
  // checkpoint). Throws core::ConfigError naming --shift for a shift outside [0, size / 2).
  TrainedBackbone(const std::string& path, int64_t shift, const std::string& verb);
  bool on() const { return bool(encoder_); }
  int64_t frame_size() const { return on() ? encoder_->options().image_size : 0; }
  int64_t num_patches() const { return encoder_->options().num_patches(); }
  int64_t feature_dim() const { return encoder_->options().feature_dim; }
  // B x P x D: the encoder on the batch's frames (shifted when in training mode), or the
  // batch's cached features when off.
  torch::Tensor Features(const learning::policy::StepBatch& batch);
  std::vector<torch::Tensor> parameters() const;
  void Train(bool training);
  void Save(const std::string& path) const;  // no-op when off

 private:
  learning::lam::PatchEncoder encoder_{nullptr};
  int64_t shift_ = 0;
};

}  // namespace anyact::tools
