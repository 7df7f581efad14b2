#pragma once
// People who walk beside the agent, in the recorded frames only: the task-irrelevant dynamics of
// the paper's stage 1 for navigation, whose houses are otherwise still. Each walker keeps to its
// own slow path in the agent's frame (a bearing and a distance, each a sinusoid drawn from the
// seed), so where it shows in the image never depends on the agent's actions, only on time. The
// walls still hide it: it is placed in the world and drawn with the house's depth order. They
// are drawn, not simulated: the agent's physics and actions are those of the empty house.
//
//   Walkers w(3, seed);
//   camera.Render(world, pose, &frame, w.At(t_seconds, pose));

#include <cstdint>
#include <vector>

#include "sim_clients/planar_nav/geometry.h"

namespace anyact::sim::nav {

// An upright cylinder standing on the floor, as the camera draws it.
struct Pillar {
  Vec2 centre;    // world metres
  double radius;  // metres
  double height;  // metres
  Rgb colour;
};

class Walkers {
 public:
  static constexpr int kMaxCount = 4;
  // A walker's centre stays within this of the optical axis, inside the camera's 45 degrees.
  static constexpr double kMaxBearingDeg = 40;
  static constexpr double kMinDistance = 0.8, kMaxDistance = 4.0;  // metres from the eye

  Walkers() = default;  // none
  // Throws core::ConfigError unless 0 <= count <= kMaxCount.
  Walkers(int count, uint64_t seed);
  // An episode's walkers: their seed is the episode id's, so its frames are the same however
  // many episodes a dataset holds or where its generation resumed.
  static Walkers ForEpisode(int count, uint64_t episode_id) {
    return Walkers(count, episode_id * 0x9e3779b97f4a7c15ULL ^ 0x57a1c3e5ULL);
  }
  // The walkers at `seconds`, placed around the agent at `pose`.
  std::vector<Pillar> At(double seconds, const Pose& pose) const;
  int count() const { return static_cast<int>(paths_.size()); }

 private:
  struct Wave {
    double centre, amplitude, frequency, phase;  // a + b sin(2 pi f t + phase)
    double At(double seconds) const;
  };
  struct Path {
    Wave bearing;   // radians, counter-clockwise from the optical axis
    Wave distance;  // metres
    double radius, height;
    Rgb colour;
  };
  std::vector<Path> paths_;
};

}  // namespace anyact::sim::nav
