#include "sim_clients/mujoco_arm/camera_motion.h"

#include <cmath>
#include <numbers>

#include "core/random.h"

namespace anyact::sim::arm {

constexpr double kTwoPi = 2 * std::numbers::pi;

CameraMotion::CameraMotion(double amplitude, uint64_t seed) : amplitude_(amplitude) {
  uint64_t rng = seed;
  for (auto& axis : waves_) {
    // 0.1-0.6 Hz: a drift over a second-long frame pair, not a shake between frames.
    for (Wave& w : axis) w = {core::Uniform(&rng, 0.1, 0.6), core::Uniform(&rng, 0, kTwoPi)};
  }
}

CameraOffset CameraMotion::At(double seconds) const {
  CameraOffset o;
  if (amplitude_ <= 0) return o;
  double v[5];
  for (int i = 0; i < 5; ++i) {
    // Two waves of half weight each: within +-1, rarely at the bound.
    v[i] = 0;
    for (const Wave& w : waves_[i])
      v[i] += 0.5 * std::sin(kTwoPi * w.frequency * seconds + w.phase);
  }
  for (int i = 0; i < 3; ++i) o.shift[i] = amplitude_ * kShift * v[i];
  o.yaw = amplitude_ * kTurn * v[3];
  o.pitch = amplitude_ * kTurn * v[4];
  return o;
}

}  // namespace anyact::sim::arm
