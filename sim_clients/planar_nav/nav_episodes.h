#pragma once
// The episodes of one split as any agent runs them, whatever moves it: the house of each episode
// (built once per seed), the start pose, the positions visited, the end conditions in
// Evaluator::Run's order (STOP, oracle success under UniVLA's protocol, the step limit) and the
// VLN-CE metrics. The navigation environment (VLN-CE's discrete actions) and robots of their own
// that drive in these houses (a velocity-commanded base) share it, so they are scored alike.
//
//   NavEpisodes episodes(std::move(split), {.max_steps = 500});
//   episodes.Reset({.task = 0});
//   episodes.house().world.Step(Action::kMoveForward);
//   episodes.Record(/*stop_called=*/false);
//   EpisodeOutcome o = episodes.Outcome();

#include <map>
#include <memory>
#include <vector>

#include "sim_clients/environment.h"
#include "sim_clients/planar_nav/camera.h"
#include "sim_clients/planar_nav/episodes.h"
#include "sim_clients/planar_nav/geodesic.h"
#include "sim_clients/planar_nav/house.h"

namespace anyact::sim::nav {

struct NavEpisodeOptions {
  int max_steps = 500;                  // steps per episode, holds included (VLN-CE's limit)
  bool stop_at_oracle_success = false;  // UniVLA's protocol
};

class NavEpisodes {
 public:
  // Throws core::RuntimeError for an episode without ground truth, core::ConfigError for a
  // non-positive max_steps.
  NavEpisodes(Split split, const NavEpisodeOptions& options);

  int size() const { return static_cast<int>(split_.episodes.size()); }
  // Starts episode spec.task (its trial must be 0) and puts the agent at its start. Throws
  // core::ConfigError naming "task" or "trial" when out of range.
  void Reset(const EpisodeSpec& spec);
  // After one step (an action or a hold): records where the agent is and whether it called
  // STOP; returns whether the episode ended.
  bool Record(bool stop_called);

  House& house() { return *house_; }  // the current episode's; Reset first
  const House& house() const { return *house_; }
  const Episode& episode() const { return *episode_; }
  const GeodesicField& field() const { return *field_; }  // to the goal, for metrics
  bool started() const { return episode_ != nullptr; }
  bool done() const { return done_; }
  int steps() const { return steps_; }
  // The metrics of the positions so far: ne, sr, osr, tl, spl, ndtw, sdtw.
  EpisodeOutcome Outcome() const;
  // What the agent sees: `camera`'s frame from its pose (rendered into `frame`, which the caller
  // keeps to reuse its buffers) and the instruction; no proprioception. Reset first.
  void Observe(const Camera& camera, Frame* frame, EnvObservation* out) const;

 private:
  Split split_;
  NavEpisodeOptions options_;
  std::map<uint64_t, std::unique_ptr<House>> houses_;  // by seed, built on first use
  House* house_ = nullptr;                             // the current episode's, in houses_
  const Episode* episode_ = nullptr;                   // in split_
  std::unique_ptr<GeodesicField> field_;               // to the episode's goal, on house_->graph
  std::vector<Vec2> positions_;                        // the start, then one per step
  bool stop_called_ = false;
  int steps_ = 0;
  bool done_ = true;  // no episode before the first Reset
};

}  // namespace anyact::sim::nav
