#pragma once
// What a decoder reads of a robot's proprioception: the values as recorded, except an axis-angle
// triple (the spec's proprio_axis_angle_at), which becomes its rotation matrix. An axis-angle
// flips sign near a half turn (a gripper pointing down sits right there), a matrix does not.
// Include only where libtorch is wanted.

#include <cstdint>

#include <torch/torch.h>

namespace anyact::learning::decoders {

// B x proprio_dim -> B x ProprioFeatureDim(proprio_dim, axis_angle_at); axis_angle_at < 0 keeps
// the values as they are.
torch::Tensor ProprioFeatures(const torch::Tensor& proprio, int64_t axis_angle_at);
int64_t ProprioFeatureDim(int64_t proprio_dim, int64_t axis_angle_at);

}  // namespace anyact::learning::decoders
