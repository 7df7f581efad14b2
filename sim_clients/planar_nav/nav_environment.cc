#include "sim_clients/planar_nav/nav_environment.h"

#include <cmath>
#include <map>
#include <vector>

#include "core/check.h"
#include "core/error.h"
#include "sim_clients/planar_nav/camera.h"
#include "sim_clients/planar_nav/episode_io.h"
#include "sim_clients/planar_nav/geodesic.h"
#include "sim_clients/planar_nav/house.h"
#include "sim_clients/planar_nav/metrics.h"

namespace anyact::sim::nav {
namespace {

constexpr char kSource[] = "nav environment";

class NavEnvironment : public sim::Environment {
 public:
  NavEnvironment(Split split, const NavEnvironmentOptions& options)
      : split_(std::move(split)),
        options_(options),
        camera_(CameraParams{.width = options.image_size, .height = options.image_size}) {
    for (const Episode& e : split_.episodes) {
      if (!split_.ground_truth.count(e.episode_id)) {
        throw core::RuntimeError("split " + split_.name + ": episode " +
                                 std::to_string(e.episode_id) + " has no ground truth");
      }
    }
  }

  int NumTasks() const override { return static_cast<int>(split_.episodes.size()); }

  void Reset(const EpisodeSpec& spec) override {
    if (spec.task < 0 || spec.task >= NumTasks()) {
      throw core::ConfigError(
          kSource, "task", std::to_string(spec.task),
          "split " + split_.name + " has episodes 0.." + std::to_string(NumTasks() - 1));
    }
    if (spec.trial != 0) {
      throw core::ConfigError(kSource, "trial", std::to_string(spec.trial),
                              "navigation episodes have one initial state, trial 0");
    }
    // As Evaluator::Run: the house (built once per seed), the goal's field, the start.
    episode_ = &split_.episodes[spec.task];
    std::unique_ptr<House>& house = houses_[episode_->house_seed];
    if (!house) house = std::make_unique<House>(episode_->house_seed);
    house_ = house.get();
    field_ = std::make_unique<GeodesicField>(house_->graph, episode_->goal);
    house_->world.Reset(episode_->start);
    positions_ = {episode_->start.position};
    stop_called_ = false;
    steps_ = 0;
    done_ = false;
  }

  void Observe(EnvObservation* out) override {
    ANYACT_CHECK(house_ != nullptr);  // Reset first
    camera_.Render(house_->world, house_->world.pose(), &frame_);
    out->width = frame_.width;
    out->height = frame_.height;
    out->rgb = frame_.rgb;
    out->proprio.clear();
    out->instruction = episode_->instruction;
  }

  StepResult Apply(std::span<const float> action) override {
    if (done_) return {{}, true};
    // Ids 0..3 after rounding to the nearest; checked before rounding, which a NaN or a huge
    // value would make undefined.
    if (action.size() != 1 || !(action[0] > -0.5f && action[0] < 3.5f)) return Hold();
    const long id = std::lround(action[0]);
    const Action a = static_cast<Action>(id);
    house_->world.Step(a);
    stop_called_ = a == Action::kStop;
    return Finish({static_cast<float>(id)});
  }

  StepResult Hold() override {
    if (done_) return {{}, true};
    // No motion; the unchanged position is recorded as a blocked move's would be.
    return Finish({});
  }

  bool Done() const override { return done_; }

  EpisodeOutcome Outcome() const override {
    EpisodeOutcome o;
    if (episode_ == nullptr) return o;
    // Evaluator::Run's scoring of the positions so far.
    const MetricsParams params;
    EpisodeInput in;
    in.positions = positions_;
    in.stop_called = stop_called_;
    in.geodesic = Geodesic();
    in.reference_path = split_.ground_truth.at(episode_->episode_id).locations;
    if (options_.stop_at_oracle_success) in = TruncateAtOracleSuccess(in, params);
    const EpisodeMetrics m = ComputeEpisodeMetrics(in, params);
    o.success = m.success > 0.5;
    o.steps = steps_;
    o.task = std::to_string(episode_->episode_id);
    o.metrics = {{"ne", m.navigation_error},
                 {"sr", m.success},
                 {"osr", m.oracle_success},
                 {"tl", m.trajectory_length},
                 {"spl", m.spl},
                 {"ndtw", m.ndtw},
                 {"sdtw", m.sdtw}};
    return o;
  }

  uint64_t StateHash() const override { return house_ ? house_->world.StateHash() : 0; }

 private:
  GeodesicFn Geodesic() const {
    const GeodesicField* field = field_.get();
    return [field](Vec2 p) { return field->DistanceFrom(p); };
  }

  // After one step (an action or a hold): record the position and check the end conditions in
  // Evaluator::Run's order: STOP, oracle success under UniVLA's protocol, the step limit.
  StepResult Finish(std::vector<float> applied) {
    positions_.push_back(house_->world.pose().position);
    ++steps_;
    const MetricsParams params;
    const bool oracle = options_.stop_at_oracle_success &&
                        field_->DistanceFrom(positions_.back()) < params.success_distance;
    done_ = stop_called_ || oracle || steps_ >= options_.max_steps;
    return {std::move(applied), done_};
  }

  Split split_;
  NavEnvironmentOptions options_;
  Camera camera_;
  Frame frame_;
  std::map<uint64_t, std::unique_ptr<House>> houses_;  // by seed, built on first use
  House* house_ = nullptr;                             // the current episode's, in houses_
  const Episode* episode_ = nullptr;                   // in split_
  std::unique_ptr<GeodesicField> field_;               // to the episode's goal, on house_->graph
  std::vector<Vec2> positions_;                        // the start, then one per step
  bool stop_called_ = false;
  int steps_ = 0;
  bool done_ = true;  // no episode before the first Reset
};

}  // namespace

std::unique_ptr<sim::Environment> MakeNavEnvironment(Split split,
                                                     const NavEnvironmentOptions& options) {
  if (options.image_size <= 0) {
    throw core::ConfigError(kSource, "image_size", std::to_string(options.image_size),
                            "must be positive");
  }
  if (options.max_steps <= 0) {
    throw core::ConfigError(kSource, "max_steps", std::to_string(options.max_steps),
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
