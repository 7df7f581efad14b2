#include "learning/lam/frame_pairs.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "embodiments/sdk/embodiment_spec.h"

namespace anyact::learning::lam {

void FramePairParams::Validate() const {
  if (!(window_s > 0) || !std::isfinite(window_s))
    throw core::ConfigError("frame pairs", "window_s", std::to_string(window_s), "must be > 0");
  if (!(discrete_rate_hz > 0) || !std::isfinite(discrete_rate_hz)) {
    throw core::ConfigError("frame pairs", "discrete_rate_hz", std::to_string(discrete_rate_hz),
                            "must be > 0");
  }
  if (stride < 1)
    throw core::ConfigError("frame pairs", "stride", std::to_string(stride), "must be >= 1");
}

int FrameInterval(const FrameClock& clock, int num_frames, const FramePairParams& params) {
  params.Validate();
  const double rate = clock.discrete ? params.discrete_rate_hz : clock.rate_hz;
  if (!(rate > 0) || !std::isfinite(rate)) {
    throw core::ConfigError("frame pairs", "control_rate_hz", std::to_string(rate),
                            "must be > 0 for a continuous-time embodiment");
  }
  if (num_frames < 2) return 0;
  const int k = static_cast<int>(std::lround(params.window_s * rate));
  return std::clamp(k, 1, num_frames - 1);
}

std::vector<FramePair> SampleFramePairs(int num_frames, int k, int stride) {
  std::vector<FramePair> pairs;
  if (k < 1 || stride < 1) return pairs;
  for (int t = 0; t + k < num_frames; t += stride) pairs.push_back({t, t + k});
  return pairs;
}

FrameClock ClockForEmbodiment(const std::string& embodiment, double control_rate_hz) {
  if (embodiments::sdk::LoadEmbodimentSpec(embodiment, "embodiment").discrete())
    return FrameClock::Discrete();
  return FrameClock::Continuous(control_rate_hz);
}

}  // namespace anyact::learning::lam
