#include "sim_clients/planar_nav/nav_episodes.h"

#include <string>

#include "core/check.h"
#include "core/error.h"
#include "sim_clients/planar_nav/metrics.h"

namespace anyact::sim::nav {
namespace {

constexpr char kSource[] = "nav environment";

}  // namespace

NavEpisodes::NavEpisodes(Split split, const NavEpisodeOptions& options)
    : split_(std::move(split)), options_(options) {
  if (options.max_steps <= 0) {
    throw core::ConfigError(kSource, "max_steps", std::to_string(options.max_steps),
                            "must be positive");
  }
  for (const Episode& e : split_.episodes) {
    if (!split_.ground_truth.count(e.episode_id)) {
      throw core::RuntimeError("split " + split_.name + ": episode " +
                               std::to_string(e.episode_id) + " has no ground truth");
    }
  }
}

void NavEpisodes::Reset(const EpisodeSpec& spec) {
  if (spec.task < 0 || spec.task >= size()) {
    throw core::ConfigError(
        kSource, "task", std::to_string(spec.task),
        "split " + split_.name + " has episodes 0.." + std::to_string(size() - 1));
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

bool NavEpisodes::Record(bool stop_called) {
  positions_.push_back(house_->world.pose().position);
  stop_called_ = stop_called;
  ++steps_;
  const MetricsParams params;
  const bool oracle = options_.stop_at_oracle_success &&
                      field_->DistanceFrom(positions_.back()) < params.success_distance;
  done_ = stop_called_ || oracle || steps_ >= options_.max_steps;
  return done_;
}

EpisodeOutcome NavEpisodes::Outcome() const {
  EpisodeOutcome o;
  if (episode_ == nullptr) return o;
  // Evaluator::Run's scoring of the positions so far.
  const MetricsParams params;
  EpisodeInput in;
  in.positions = positions_;
  in.stop_called = stop_called_;
  const GeodesicField* field = field_.get();
  in.geodesic = [field](Vec2 p) { return field->DistanceFrom(p); };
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

void NavEpisodes::Observe(const Camera& camera, Frame* frame, EnvObservation* out) const {
  ANYACT_CHECK(started());  // Reset first
  camera.Render(house_->world, house_->world.pose(), frame);
  out->width = frame->width;
  out->height = frame->height;
  out->rgb = frame->rgb;
  out->proprio.clear();
  out->instruction = episode_->instruction;
}

}  // namespace anyact::sim::nav
