#pragma once
// Objects that wander over the table in the recorded frames only: the "other agents" of the
// paper's task-irrelevant dynamics, which LIBERO's still scenes never show. They are drawn, not
// simulated, so the physics and the actions of a demo are those of the undisturbed scene. Each
// sphere slides along a slow Lissajous path whose centre, size, speed and colour come from the
// seed; or, with Motion::kJump, hops between kJumpSpots fixed spots (a change that one token of
// a 16-code codebook can hold exactly, so a test can tell codebook capacity from motion size).
//
//   Distractors d(2, seed);
//   renderer.Render(model, data, "agentview", &rgb, {}, d.At(t_seconds));

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace anyact::sim::arm {

struct VisualSphere {
  std::array<double, 3> pos{};  // world metres
  double radius = 0;
  std::array<float, 4> rgba{};
};

class Distractors {
 public:
  enum class Motion { kSway, kJump };
  static constexpr int kMaxCount = 4;
  // Jump mode: the spots form a 4 x 4 grid over the reach; each sphere stays 0.3-0.6 s on one,
  // shorter than every embodiment's ~1 s frame pair, so o_t+k's spot is a fresh draw.
  static constexpr int kJumpSpots = 16;
  static constexpr double kMinDwell = 0.3, kMaxDwell = 0.6;
  // Where the paths may go: the work area every arm camera looks at, metres from the table centre.
  static constexpr double kReachX = 0.35, kReachY = 0.4;
  // The largest size factor: spheres of up to 12 cm on up to 30 cm of sway still stay in reach.
  static constexpr double kMaxScale = 2.0;

  Distractors() = default;  // none
  // Throws core::ConfigError unless 0 <= count <= kMaxCount and 0.25 <= scale <= kMaxScale.
  // scale multiplies each sphere's radius and sway (so its speed too); the draws do not depend
  // on it (nor on motion), so a scale of 1 with kSway gives the paths of earlier datasets.
  Distractors(int count, uint64_t seed, double scale = 1.0, Motion motion = Motion::kSway);
  std::vector<VisualSphere> At(double seconds) const;
  int count() const { return static_cast<int>(paths_.size()); }
  double scale() const { return scale_; }
  Motion motion() const { return motion_; }

  // The names of Motion's values, in its order (the CLI's choices read them too).
  static constexpr std::array<const char*, 2> kMotionNames = {"sway", "jump"};
  // A name of kMotionNames; anything else is a core::ConfigError naming `key` and the value.
  static Motion MotionFromName(const std::string& name, const std::string& key);
  static const char* Name(Motion motion) { return kMotionNames[static_cast<int>(motion)]; }

 private:
  struct Path {
    double centre[2], amplitude[2], frequency[2], phase[2];  // x and y
    double radius;
    std::array<float, 4> rgba;
    uint64_t jump_seed;    // jump mode: hashed with the dwell's index into a spot
    double dwell, offset;  // jump mode: seconds per spot, and where in its first dwell t = 0 is
  };
  static std::array<double, 2> JumpSpot(const Path& p, double seconds);

  std::vector<Path> paths_;
  double scale_ = 1.0;
  Motion motion_ = Motion::kSway;
};

}  // namespace anyact::sim::arm
