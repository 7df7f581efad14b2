#include "sim_clients/mujoco_arm/distractors.h"

#include <cmath>
#include <numbers>
#include <string>

#include "core/error.h"
#include "core/random.h"

namespace anyact::sim::arm {

constexpr double kTwoPi = 2 * std::numbers::pi;

Distractors::Distractors(int count, uint64_t seed, double scale, Motion motion)
    : scale_(scale), motion_(motion) {
  if (count < 0 || count > kMaxCount) {
    throw core::ConfigError("distractors", "count", std::to_string(count),
                            "must be in [0, " + std::to_string(kMaxCount) + "]");
  }
  if (!(scale >= 0.25 && scale <= kMaxScale)) {
    throw core::ConfigError("distractors", "scale", std::to_string(scale),
                            "must be in [0.25, " + std::to_string(kMaxScale) + "]");
  }
  uint64_t rng = seed;
  uint64_t jump_rng = seed ^ 0x6a09e667f3bcc909ULL;  // its own stream: sway paths stay as they were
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
    p.jump_seed = core::SplitMix(&jump_rng);
    p.dwell = core::Uniform(&jump_rng, kMinDwell, kMaxDwell);
    p.offset = core::Uniform(&jump_rng, 0, p.dwell);
    paths_.push_back(p);
  }
}

Distractors::Motion Distractors::MotionFromName(const std::string& name, const std::string& key) {
  for (size_t i = 0; i < kMotionNames.size(); ++i) {
    if (name == kMotionNames[i]) return static_cast<Motion>(i);
  }
  throw core::ConfigError("distractors", key, name, "must be sway or jump");
}

std::array<double, 2> Distractors::JumpSpot(const Path& p, double seconds) {
  constexpr int kSide = 4;
  static_assert(kSide * kSide == kJumpSpots);
  uint64_t h = p.jump_seed ^ static_cast<uint64_t>(std::floor((seconds + p.offset) / p.dwell));
  const int spot = static_cast<int>(core::SplitMix(&h) % kJumpSpots);
  // Cell centres of the grid: +-1/8 and +-3/8 of each reach's full width.
  const double gx = (spot % kSide + 0.5) / kSide, gy = (spot / kSide + 0.5) / kSide;
  return {kReachX * (2 * gx - 1), kReachY * (2 * gy - 1)};
}

std::vector<VisualSphere> Distractors::At(double seconds) const {
  std::vector<VisualSphere> out;
  out.reserve(paths_.size());
  for (const Path& p : paths_) {
    VisualSphere s;
    if (motion_ == Motion::kJump) {
      const auto xy = JumpSpot(p, seconds);
      s.pos[0] = xy[0], s.pos[1] = xy[1];
    } else {
      for (int a = 0; a < 2; ++a) {
        s.pos[a] =
            p.centre[a] + p.amplitude[a] * std::sin(kTwoPi * p.frequency[a] * seconds + p.phase[a]);
      }
    }
    s.pos[2] = p.radius;  // resting on the table top (z = 0)
    s.radius = p.radius;
    s.rgba = p.rgba;
    out.push_back(s);
  }
  return out;
}

}  // namespace anyact::sim::arm
