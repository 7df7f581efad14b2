#pragma once
// Objects that wander over the table in the recorded frames only: the "other agents" of the
// paper's task-irrelevant dynamics, which LIBERO's still scenes never show. They are drawn, not
// simulated, so the physics and the actions of a demo are those of the undisturbed scene. Each
// sphere slides along a slow Lissajous path whose centre, size, speed and colour come from the
// seed.
//
//   Distractors d(2, seed);
//   renderer.Render(model, data, "agentview", &rgb, {}, d.At(t_seconds));

#include <array>
#include <cstdint>
#include <vector>

namespace anyact::sim::arm {

struct VisualSphere {
  std::array<double, 3> pos{};  // world metres
  double radius = 0;
  std::array<float, 4> rgba{};
};

class Distractors {
 public:
  static constexpr int kMaxCount = 4;
  // Where the paths may go: the work area every arm camera looks at, metres from the table centre.
  static constexpr double kReachX = 0.35, kReachY = 0.4;

  Distractors() = default;  // none
  // Throws core::ConfigError unless 0 <= count <= kMaxCount.
  Distractors(int count, uint64_t seed);
  std::vector<VisualSphere> At(double seconds) const;
  int count() const { return static_cast<int>(paths_.size()); }

 private:
  struct Path {
    double centre[2], amplitude[2], frequency[2], phase[2];  // x and y
    double radius;
    std::array<float, 4> rgba;
  };
  std::vector<Path> paths_;
};

}  // namespace anyact::sim::arm
