#pragma once
// A slowly wandering camera, as a hand-held or head-mounted one: the task-irrelevant change the
// paper's stage-1 codebook is meant to absorb ("camera-induced motion"), which fixed LIBERO
// cameras never show. Each axis is a sum of two slow sinusoids whose frequencies and phases are
// drawn from the seed, so a demo's camera path is smooth, bounded and reproducible.
//
//   CameraMotion motion(1.0, seed);
//   renderer.Render(model, data, "agentview", &rgb, motion.At(t_seconds));

#include <array>
#include <cstdint>

namespace anyact::sim::arm {

// A displacement of a camera from its pose in the model: a shift in world metres, then a turn
// about the world vertical (yaw) and about the camera's own horizontal axis (pitch), radians.
struct CameraOffset {
  std::array<double, 3> shift{};
  double yaw = 0, pitch = 0;
};

class CameraMotion {
 public:
  static constexpr double kShift = 0.03;  // metres per axis at amplitude 1
  static constexpr double kTurn = 0.05;   // radians (about 3 degrees) at amplitude 1

  CameraMotion() = default;  // amplitude 0: the model's camera, unmoved
  CameraMotion(double amplitude, uint64_t seed);
  CameraOffset At(double seconds) const;
  double amplitude() const { return amplitude_; }

 private:
  struct Wave {
    double frequency = 0, phase = 0;  // Hz, radians
  };
  double amplitude_ = 0;
  std::array<std::array<Wave, 2>, 5> waves_{};  // x, y, z, yaw, pitch
};

}  // namespace anyact::sim::arm
