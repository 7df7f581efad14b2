#include "sim_clients/planar_nav/nav_environment.h"

#include <cmath>
#include <vector>

#include "core/error.h"
#include "sim_clients/planar_nav/camera.h"
#include "sim_clients/planar_nav/episode_io.h"
#include "sim_clients/planar_nav/nav_episodes.h"

namespace anyact::sim::nav {
namespace {

constexpr char kSource[] = "nav environment";

class NavEnvironment : public sim::Environment {
 public:
  NavEnvironment(Split split, const NavEnvironmentOptions& options)
      : episodes_(std::move(split), {.max_steps = options.max_steps,
                                     .stop_at_oracle_success = options.stop_at_oracle_success}),
        camera_(CameraParams{.width = options.image_size, .height = options.image_size}) {}

  int NumTasks() const override { return episodes_.size(); }
  void Reset(const EpisodeSpec& spec) override { episodes_.Reset(spec); }

  void Observe(EnvObservation* out) override { episodes_.Observe(camera_, &frame_, out); }

  StepResult Apply(std::span<const float> action) override {
    if (episodes_.done()) return {{}, true};
    // Ids 0..3 after rounding to the nearest; checked before rounding, which a NaN or a huge
    // value would make undefined.
    if (action.size() != 1 || !(action[0] > -0.5f && action[0] < 3.5f)) return Hold();
    const long id = std::lround(action[0]);
    const Action a = static_cast<Action>(id);
    episodes_.house().world.Step(a);
    return {{static_cast<float>(id)}, episodes_.Record(a == Action::kStop)};
  }

  StepResult Hold() override {
    if (episodes_.done()) return {{}, true};
    // No motion; the unchanged position is recorded as a blocked move's would be.
    return {{}, episodes_.Record(false)};
  }

  bool Done() const override { return episodes_.done(); }
  EpisodeOutcome Outcome() const override { return episodes_.Outcome(); }
  uint64_t StateHash() const override {
    return episodes_.started() ? episodes_.house().world.StateHash() : 0;
  }

 private:
  NavEpisodes episodes_;
  Camera camera_;
  Frame frame_;
};

}  // namespace

std::unique_ptr<sim::Environment> MakeNavEnvironment(Split split,
                                                     const NavEnvironmentOptions& options) {
  if (options.image_size <= 0) {
    throw core::ConfigError(kSource, "image_size", std::to_string(options.image_size),
                            "must be positive");
  }
  return std::make_unique<NavEnvironment>(std::move(split), options);
}

Split LoadOrGenerateSplit(const std::string& episodes_dir, const std::string& split, double scale) {
  if (!episodes_dir.empty()) return ReadSplit(episodes_dir, split);
  std::string known;
  for (const SplitSpec& spec : DefaultSplits(scale)) {
    if (spec.name == split) return GenerateSplit(spec);
    known += (known.empty() ? "" : ", ") + spec.name;
  }
  throw core::ConfigError(kSource, "--nav", split, "not a split; known: " + known);
}

}  // namespace anyact::sim::nav
