#include "learning/decoders/proprio_features.h"

namespace anyact::learning::decoders {

int64_t ProprioFeatureDim(int64_t proprio_dim, int64_t axis_angle_at) {
  return axis_angle_at < 0 ? proprio_dim : proprio_dim + 6;
}

torch::Tensor ProprioFeatures(const torch::Tensor& proprio, int64_t axis_angle_at) {
  if (axis_angle_at < 0) return proprio;
  const torch::Tensor v = proprio.slice(1, axis_angle_at, axis_angle_at + 3);
  const torch::Tensor theta = v.norm(2, 1, true);  // B x 1
  // Rodrigues: R = I + a [v]x + b [v]x^2, with a = sin(t)/t and b = (1 - cos(t))/t^2, whose
  // limits at t = 0 are 1 and 1/2.
  const torch::Tensor small = theta.lt(1e-4);
  const torch::Tensor t = torch::where(small, torch::ones_like(theta), theta);
  const torch::Tensor a = torch::where(small, torch::ones_like(theta), torch::sin(t) / t);
  const torch::Tensor b =
      torch::where(small, torch::full_like(theta, 0.5), (1 - torch::cos(t)) / (t * t));
  const torch::Tensor x = v.select(1, 0), y = v.select(1, 1), z = v.select(1, 2);
  const torch::Tensor zero = torch::zeros_like(x);
  const torch::Tensor k = torch::stack({zero, -z, y, z, zero, -x, -y, x, zero}, 1).view({-1, 3, 3});
  const torch::Tensor r =
      torch::eye(3).unsqueeze(0) + a.unsqueeze(2) * k + b.unsqueeze(2) * torch::matmul(k, k);
  return torch::cat(
      {proprio.slice(1, 0, axis_angle_at), r.flatten(1), proprio.slice(1, axis_angle_at + 3)}, 1);
}

}  // namespace anyact::learning::decoders
