// The differential-drive base's binding: the navigation houses (sim_clients/planar_nav) driven
// by velocities, its own camera, the wheels' joint speed limit, and the pursuit expert for
// demos. No DDS, threads, locks or clocks.
#include <algorithm>
#include <cmath>
#include <memory>
#include <span>
#include <vector>

#include "core/error.h"
#include "embodiments/robot_binding.h"
#include "sim_clients/planar_nav/camera.h"
#include "sim_clients/planar_nav/nav_environment.h"
#include "sim_clients/planar_nav/nav_episodes.h"
#include "sim_clients/planar_nav/pursuit_expert.h"

namespace anyact::embodiments::diff_drive {
namespace {

namespace nav = sim::nav;

// Two wheels 0.3 m apart, each at most 0.6 m/s: |linear| + |angular| x 0.15 <= 0.6, a limit the
// spec's per-dimension ranges cannot state. Commands beyond it are scaled down together, so the
// base keeps the arc's curvature.
constexpr double kHalfTrack = 0.15;  // metres
constexpr double kWheelSpeed = 0.6;  // m/s

void LimitWheels(float& linear, float& angular) {
  const double need = std::abs(linear) + std::abs(angular) * kHalfTrack;
  if (need <= kWheelSpeed) return;
  const float scale = static_cast<float>(kWheelSpeed / need);
  linear *= scale, angular *= scale;
}

class DiffDriveEnvironment : public sim::Environment {
 public:
  DiffDriveEnvironment(const sdk::EmbodimentSpec& spec, nav::Split split,
                       const nav::NavEpisodeOptions& options)
      : spec_(spec),
        episodes_(std::move(split), options),
        camera_(nav::CameraParams{.width = spec.camera.width,
                                  .height = spec.camera.height,
                                  .hfov_deg = spec.camera.hfov_deg,
                                  .eye_height = spec.sim.eye_height_m}) {}

  int NumTasks() const override { return episodes_.size(); }

  void Reset(const sim::EpisodeSpec& e) override {
    episodes_.Reset(e);
    expert_.Start(episodes_.house(), episodes_.episode().goal);
    blocked_ = false;
  }

  void Observe(sim::EnvObservation* out) override { episodes_.Observe(camera_, &frame_, out); }

  sim::StepResult Apply(std::span<const float> action) override {
    if (episodes_.done()) return {{}, true};
    if (action.size() != 3 ||
        !std::all_of(action.begin(), action.end(), [](float v) { return std::isfinite(v); }))
      return Hold();
    std::vector<float> a(3);
    for (int i = 0; i < 3; ++i)
      a[i] = std::clamp(action[i], float(spec_.actions[i].low), float(spec_.actions[i].high));
    a[2] = a[2] >= 0.5f ? 1.0f : 0.0f;
    LimitWheels(a[0], a[1]);
    if (a[2] > 0) return {{0, 0, 1}, episodes_.Record(true)};  // stops where it stands
    blocked_ = episodes_.house().world.Drive(a[0], a[1], 1.0 / spec_.control_rate_hz);
    return {std::move(a), episodes_.Record(false)};
  }

  sim::StepResult Hold() override {
    if (episodes_.done()) return {{}, true};
    return {{0, 0, 0}, episodes_.Record(false)};  // standing still
  }

  bool Done() const override { return episodes_.done(); }
  sim::EpisodeOutcome Outcome() const override { return episodes_.Outcome(); }
  uint64_t StateHash() const override {
    return episodes_.started() ? episodes_.house().world.StateHash() : 0;
  }

  bool ExpertAction(std::vector<float>* action) override {
    const nav::VelocityCommand c = expert_.Next(episodes_.house().world, blocked_);
    *action = {float(c.linear), float(c.angular), c.stop ? 1.0f : 0.0f};
    return true;
  }

 private:
  sdk::EmbodimentSpec spec_;
  nav::NavEpisodes episodes_;
  nav::Camera camera_;
  nav::Frame frame_;
  nav::PursuitExpert expert_;
  bool blocked_ = false;  // the last move fell short: the expert re-plans after a few
};

}  // namespace
}  // namespace anyact::embodiments::diff_drive

ANYACT_ROBOT_BINDING(diff_drive) {
  return {.environment = [](const sdk::EmbodimentSpec& spec,
                            const RobotOptions& o) -> std::unique_ptr<sim::Environment> {
            const int max_steps = o.max_steps > 0 ? o.max_steps : spec.sim.max_steps;
            return std::make_unique<diff_drive::DiffDriveEnvironment>(
                spec,
                sim::nav::LoadOrGenerateSplit(
                    o.nav_episodes, o.suite.empty() ? "val_unseen" : o.suite, o.nav_scale),
                sim::nav::NavEpisodeOptions{.max_steps = max_steps,
                                            .stop_at_oracle_success = o.oracle_stop});
          },
          // Decoded chunks obey the wheels' limit before they are ensembled, as executed ones do.
          .adapt_chunk =
              [](const sdk::EmbodimentSpec&, sdk::ActionChunk& chunk) {
                for (int i = 0; i < chunk.chunk_size; ++i)
                  diff_drive::LimitWheels(chunk.values[size_t(i) * 3],
                                          chunk.values[size_t(i) * 3 + 1]);
              }};
}
