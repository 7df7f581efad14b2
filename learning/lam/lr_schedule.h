#pragma once
// The learning rate of one training step: a linear warm-up, then either constant or a cosine
// decay to final_fraction of the base rate at the last step. Stateless in the step, so a run
// resumed at step s continues the same curve. Torch-free.
//
//   LrSchedule s{.base = 1e-3, .warmup = 100, .total = 6000, .kind = LrSchedule::kCosine};
//   s.At(50);    // 5e-4, half way up the warm-up
//   s.At(6000);  // 1e-4, the floor

#include <cstdint>
#include <string>
#include <string_view>

namespace anyact::learning::lam {

struct LrSchedule {
  enum Kind { kConstant, kCosine };
  static constexpr std::string_view kKindNames[] = {"constant", "cosine"};

  double base = 3e-4;
  int64_t warmup = 100;
  int64_t total = 2000;  // the step the cosine reaches its floor
  Kind kind = kConstant;
  double final_fraction = 0.1;

  double At(int64_t step) const;
  // Throws core::ConfigError naming `flag` for an unknown name.
  static Kind KindFromName(const std::string& name, const std::string& flag);
};

}  // namespace anyact::learning::lam
