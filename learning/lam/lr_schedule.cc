#include "learning/lam/lr_schedule.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/error.h"

namespace anyact::learning::lam {

double LrSchedule::At(int64_t step) const {
  const double up = std::min(1.0, static_cast<double>(step) / std::max<int64_t>(warmup, 1));
  if (kind == kConstant || step <= warmup) return base * up;
  const double span = static_cast<double>(std::max<int64_t>(total - warmup, 1));
  const double t = std::clamp(static_cast<double>(step - warmup) / span, 0.0, 1.0);
  const double cosine = 0.5 * (1.0 + std::cos(std::numbers::pi * t));
  return base * (final_fraction + (1.0 - final_fraction) * cosine);
}

LrSchedule::Kind LrSchedule::KindFromName(const std::string& name, const std::string& flag) {
  for (size_t i = 0; i < std::size(kKindNames); ++i)
    if (name == kKindNames[i]) return static_cast<Kind>(i);
  throw core::ConfigError("train lam", flag, name, "must be constant or cosine");
}

}  // namespace anyact::learning::lam
