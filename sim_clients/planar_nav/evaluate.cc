#include "sim_clients/planar_nav/evaluate.h"

#include <random>

#include "sim_clients/planar_nav/expert.h"

namespace anyact::sim::nav {

Agent RandomAgent(uint64_t seed) {
  auto rng = std::make_shared<std::mt19937_64>(seed);
  return [rng](const Pose&, int) {
    std::discrete_distribution<int> pick({2, 68, 15, 15});
    return static_cast<Action>(pick(*rng));
  };
}

Agent ForwardOnlyAgent() {
  return [](const Pose&, int step) { return step < 37 ? Action::kMoveForward : Action::kStop; };
}

House& Evaluator::HouseOf(uint64_t seed) {
  auto& h = houses_[seed];
  if (!h) h = std::make_shared<House>(seed);
  return *h;
}

EpisodeMetrics Evaluator::Run(const Episode& episode, const GroundTruth& gt, const Agent* agent,
                              Trajectory* trajectory) {
  House& house = HouseOf(episode.house_seed);
  const GeodesicField field(house.graph, episode.goal);
  house.world.Reset(episode.start);
  EpisodeInput in;
  in.geodesic = [&field](Vec2 p) { return field.DistanceFrom(p); };
  in.reference_path = gt.locations;
  if (agent == nullptr) {
    ExpertParams ep;
    ep.max_steps = params_.max_steps;
    const Rollout r = RunExpert(&house.world, GeodesicField(house.expert_graph, episode.goal), ep);
    in.positions = r.positions;
    in.stop_called = r.stopped;
    expert_mix_.Add(r);
  } else {
    in.positions.push_back(episode.start.position);
    for (int step = 0; step < params_.max_steps; ++step) {
      const Action a = (*agent)(house.world.pose(), step);
      house.world.Step(a);
      in.positions.push_back(house.world.pose().position);
      if (a == Action::kStop) {
        in.stop_called = true;
        break;
      }
      if (params_.stop_at_oracle_success &&
          in.geodesic(in.positions.back()) < params_.metrics.success_distance) {
        break;
      }
    }
  }
  if (params_.stop_at_oracle_success) in = TruncateAtOracleSuccess(in, params_.metrics);
  if (trajectory) {
    trajectory->positions = in.positions;
    trajectory->stop_called = in.stop_called;
    trajectory->geodesic.clear();
    for (Vec2 p : in.positions) trajectory->geodesic.push_back(in.geodesic(p));
  }
  return ComputeEpisodeMetrics(in, params_.metrics);
}

}  // namespace anyact::sim::nav
