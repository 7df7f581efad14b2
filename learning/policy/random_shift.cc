#include "learning/policy/random_shift.h"

namespace anyact::learning::policy {

namespace F = torch::nn::functional;

torch::Tensor RandomShift(const torch::Tensor& frames, int64_t pad) {
  TORCH_CHECK(frames.dim() == 4, "random shift: frames ", frames.sizes(), " are not B x C x H x W");
  TORCH_CHECK(pad >= 0, "random shift: pad ", pad, " is negative");
  if (pad == 0) return frames;
  const int64_t b = frames.size(0), h = frames.size(2), w = frames.size(3);
  const torch::Tensor padded =
      F::pad(frames, F::PadFuncOptions({pad, pad, pad, pad}).mode(torch::kReplicate));
  const torch::Tensor offsets = torch::randint(2 * pad + 1, {b, 2}, torch::kLong);
  const auto at = offsets.accessor<int64_t, 2>();
  std::vector<torch::Tensor> out;
  out.reserve(size_t(b));
  for (int64_t i = 0; i < b; ++i)
    out.push_back(padded[i].narrow(1, at[i][0], h).narrow(2, at[i][1], w));
  return torch::stack(out);
}

}  // namespace anyact::learning::policy
