#include "sim_clients/mujoco_arm/distractors.h"

#include <cmath>
#include <numbers>
#include <string>

#include "core/error.h"
#include "core/random.h"

namespace anyact::sim::arm {

constexpr double kTwoPi = 2 * std::numbers::pi;

Distractors::Distractors(int count, uint64_t seed, double scale) : scale_(scale) {
  if (count < 0 || count > kMaxCount) {
    throw core::ConfigError("distractors", "count", std::to_string(count),
                            "must be in [0, " + std::to_string(kMaxCount) + "]");
  }
  if (!(scale >= 0.25 && scale <= kMaxScale)) {
    throw core::ConfigError("distractors", "scale", std::to_string(scale),
                            "must be in [0.25, " + std::to_string(kMaxScale) + "]");
  }
  uint64_t rng = seed;
  for (int i = 0; i < count; ++i) {
    Path p;
    for (int a = 0; a < 2; ++a) {
      const double reach = a == 0 ? kReachX : kReachY;
      // 5-15 cm of sway at 0.1-0.4 Hz: up to about 0.4 m/s, as fast as the arms move.
      p.amplitude[a] = scale * core::Uniform(&rng, 0.05, 0.15);
      p.centre[a] = core::Uniform(&rng, -reach + p.amplitude[a], reach - p.amplitude[a]);
      p.frequency[a] = core::Uniform(&rng, 0.1, 0.4);
      p.phase[a] = core::Uniform(&rng, 0, kTwoPi);
    }
    p.radius = scale * core::Uniform(&rng, 0.04, 0.06);
    // A saturated colour: one channel high, one low, one anywhere.
    const int hi = static_cast<int>(core::SplitMix(&rng) % 3);
    const int lo = (hi + 1 + static_cast<int>(core::SplitMix(&rng) % 2)) % 3;
    for (int c = 0; c < 3; ++c) p.rgba[c] = static_cast<float>(core::Uniform(&rng, 0.1, 0.9));
    p.rgba[hi] = 0.95f, p.rgba[lo] = 0.1f, p.rgba[3] = 1.0f;
    paths_.push_back(p);
  }
}

std::vector<VisualSphere> Distractors::At(double seconds) const {
  std::vector<VisualSphere> out;
  out.reserve(paths_.size());
  for (const Path& p : paths_) {
    VisualSphere s;
    for (int a = 0; a < 2; ++a) {
      s.pos[a] =
          p.centre[a] + p.amplitude[a] * std::sin(kTwoPi * p.frequency[a] * seconds + p.phase[a]);
    }
    s.pos[2] = p.radius;  // resting on the table top (z = 0)
    s.radius = p.radius;
    s.rgba = p.rgba;
    out.push_back(s);
  }
  return out;
}

}  // namespace anyact::sim::arm
