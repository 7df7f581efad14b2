#include "tools/trained_backbone.h"

#include "core/error.h"
#include "learning/policy/random_shift.h"

namespace anyact::tools {

TrainedBackbone::TrainedBackbone(const std::string& path, int64_t shift, const std::string& verb)
    : encoder_(learning::lam::LoadPatchEncoder(path)), shift_(shift) {
  if (shift < 0 || shift >= encoder_->options().image_size / 2)
    throw core::ConfigError(verb, "--shift", std::to_string(shift),
                            "must be in [0, " + std::to_string(encoder_->options().image_size / 2) +
                                ") at the backbone's " +
                                std::to_string(encoder_->options().image_size) + " px");
  for (auto& t : encoder_->parameters()) t.set_requires_grad(true);
}

torch::Tensor TrainedBackbone::Features(const learning::policy::StepBatch& batch) {
  if (!on()) return batch.features;
  return encoder_->forward(
      encoder_->is_training() ? learning::policy::RandomShift(batch.frames, shift_) : batch.frames);
}

std::vector<torch::Tensor> TrainedBackbone::parameters() const {
  return on() ? encoder_->parameters() : std::vector<torch::Tensor>{};
}

void TrainedBackbone::Train(bool training) {
  if (on()) encoder_->train(training);
}

void TrainedBackbone::Save(const std::string& path) const {
  if (on()) learning::lam::SavePatchEncoder(encoder_, path);
}

}  // namespace anyact::tools
