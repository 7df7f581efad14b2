#pragma once
// DrQ's image augmentation for a backbone trained with its head: pad each frame by `pad` pixels
// (edge pixels repeated) and crop it back at a random offset, drawn with torch's generator.
// Include only where libtorch is wanted.

#include <cstdint>

#include <torch/torch.h>

namespace anyact::learning::policy {

// frames: B x C x H x W -> B x C x H x W, each frame shifted by up to +-pad pixels per axis.
torch::Tensor RandomShift(const torch::Tensor& frames, int64_t pad);

}  // namespace anyact::learning::policy
