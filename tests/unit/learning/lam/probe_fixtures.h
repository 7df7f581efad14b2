#pragma once
// Shared by the probe tests: tiny demos with scripted actions and a one-feature backbone.

#include <string>

#include <torch/torch.h>

#include "learning/datasets/hdf5_dataset.h"
#include "learning/lam/patch_backbone.h"

namespace anyact::learning::lam {

// steps black 4 x 4 frames with one action dimension that cycles 0..3 (phase set by seed).
inline Demo MakeDemo(const std::string& embodiment, float rate, int steps, int seed) {
  Demo d;
  d.embodiment = embodiment;
  d.control_rate_hz = rate;
  d.num_steps = steps;
  d.height = d.width = 4;
  d.frames.assign(static_cast<size_t>(steps) * 4 * 4 * 3, 0);
  d.action_dim = 1;
  for (int t = 0; t < steps; ++t) d.actions.push_back(static_cast<float>((t * 7 + seed) % 4));
  return d;
}

// A test double of the backbone: one patch whose one feature is the frame's mean pixel.
class MeanPixelBackbone : public Backbone {
 public:
  torch::Tensor Encode(const torch::Tensor& frames) override {
    return frames.mean({1, 2, 3}).view({-1, 1, 1});
  }
  int64_t num_patches() const override { return 1; }
  int64_t feature_dim() const override { return 1; }
  int64_t image_size() const override { return 4; }
  std::string name() const override { return "mean pixel"; }
};

}  // namespace anyact::learning::lam
