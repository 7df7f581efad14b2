#include "sim_clients/planar_nav/walkers.h"

#include <cmath>
#include <numbers>
#include <string>

#include "core/error.h"
#include "core/random.h"

namespace anyact::sim::nav {

constexpr double kTwoPi = 2 * std::numbers::pi;
constexpr double kDeg = std::numbers::pi / 180;

double Walkers::Wave::At(double seconds) const {
  return centre + amplitude * std::sin(kTwoPi * frequency * seconds + phase);
}

Walkers::Walkers(int count, uint64_t seed) {
  if (count < 0 || count > kMaxCount) {
    throw core::ConfigError("walkers", "count", std::to_string(count),
                            "must be in [0, " + std::to_string(kMaxCount) + "]");
  }
  uint64_t rng = seed;
  for (int i = 0; i < count; ++i) {
    Path p;
    // 10-25 degrees of sway at 0.15-0.4 Hz: up to about 60 degrees/s across the image, near the
    // expert's 75 degrees/s of turning, so a walker moves about as much as a turn does.
    p.bearing.amplitude = core::Uniform(&rng, 10, 25) * kDeg;
    const double bearing_room = kMaxBearingDeg * kDeg - p.bearing.amplitude;
    p.bearing.centre = core::Uniform(&rng, -bearing_room, bearing_room);
    p.bearing.frequency = core::Uniform(&rng, 0.15, 0.4);
    p.bearing.phase = core::Uniform(&rng, 0, kTwoPi);
    // Nearer and farther by 0.3-0.8 m: a walker grows and shrinks as a forward step makes it do.
    p.distance.amplitude = core::Uniform(&rng, 0.3, 0.8);
    p.distance.centre = core::Uniform(&rng, kMinDistance + p.distance.amplitude,
                                      kMaxDistance - p.distance.amplitude);
    p.distance.frequency = core::Uniform(&rng, 0.15, 0.4);
    p.distance.phase = core::Uniform(&rng, 0, kTwoPi);
    p.radius = core::Uniform(&rng, 0.18, 0.28);
    p.height = core::Uniform(&rng, 1.3, 1.9);
    // A saturated colour, one channel high and one low, so a walker stands out from the rooms.
    const int hi = static_cast<int>(core::SplitMix(&rng) % 3);
    const int lo = (hi + 1 + static_cast<int>(core::SplitMix(&rng) % 2)) % 3;
    unsigned char c[3];
    for (auto& v : c) v = static_cast<unsigned char>(core::Uniform(&rng, 30, 230));
    c[hi] = 240, c[lo] = 25;
    p.colour = {c[0], c[1], c[2]};
    paths_.push_back(p);
  }
}

std::vector<Pillar> Walkers::At(double seconds, const Pose& pose) const {
  std::vector<Pillar> out;
  out.reserve(paths_.size());
  for (const Path& p : paths_) {
    const Vec2 offset = FromAngle(pose.yaw + p.bearing.At(seconds)) * p.distance.At(seconds);
    out.push_back({pose.position + offset, p.radius, p.height, p.colour});
  }
  return out;
}

}  // namespace anyact::sim::nav
