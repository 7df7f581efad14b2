#include "sim_clients/planar_nav/episodes.h"

#include <memory>
#include <numbers>
#include <random>

#include "sim_clients/planar_nav/expert.h"
#include "sim_clients/planar_nav/geodesic.h"
#include "sim_clients/planar_nav/house.h"
#include "sim_clients/planar_nav/instructions.h"

namespace anyact::sim::nav {
namespace {

constexpr int kInstructionsPerPath = 3;
constexpr uint64_t kTrainHouses = 61, kUnseenHouses = 11;
// Ids of one split are id_base + 1.. and stay below the next split's base even at scale 1.
constexpr uint64_t kSplitIdStride = 1000000;

Vec2 FreePoint(const House& h, std::mt19937_64& rng) {
  for (;;) {
    const Room& r =
        h.plan.rooms[std::uniform_int_distribution<size_t>(0, h.plan.rooms.size() - 1)(rng)];
    const Vec2 p{std::uniform_real_distribution<double>(r.bounds.min.x, r.bounds.max.x)(rng),
                 std::uniform_real_distribution<double>(r.bounds.min.y, r.bounds.max.y)(rng)};
    // The clearance keeps starts and goals off furniture edges and out of doorways.
    if (h.world.IsFree(p, 0.1)) return p;
  }
}

}  // namespace

std::vector<SplitSpec> DefaultSplits(double scale) {
  auto count = [&](int n) { return std::max(kInstructionsPerPath, static_cast<int>(n * scale)); };
  std::vector<uint64_t> train, unseen;
  for (uint64_t i = 0; i < kTrainHouses; ++i) train.push_back(1000 + i);
  for (uint64_t i = 0; i < kUnseenHouses; ++i) unseen.push_back(5000 + i);
  // As in R2R, an episode or trajectory id names one split's episode only.
  return {{"train", count(10819), 11, train, 5.0, 25.0, 0},
          {"val_seen", count(778), 22, train, 5.0, 25.0, kSplitIdStride},
          {"val_unseen", count(1839), 33, unseen, 5.0, 25.0, 2 * kSplitIdStride}};
}

Split GenerateSplit(const SplitSpec& spec, const std::function<void(int, int)>& progress) {
  Split split;
  split.name = spec.name;
  std::mt19937_64 rng(spec.seed);
  std::vector<std::unique_ptr<House>> houses;
  for (uint64_t seed : spec.houses) houses.push_back(std::make_unique<House>(seed));
  const int wanted = (spec.episodes + kInstructionsPerPath - 1) / kInstructionsPerPath;
  uint64_t next_episode = spec.id_base + 1;
  while (split.paths < wanted) {
    const size_t hi = std::uniform_int_distribution<size_t>(0, houses.size() - 1)(rng);
    House& house = *houses[hi];
    const Vec2 start = FreePoint(house, rng), goal = FreePoint(house, rng);
    const double yaw =
        std::uniform_real_distribution<double>(-std::numbers::pi, std::numbers::pi)(rng);
    GeodesicField field(house.graph, goal);
    const double distance = field.DistanceFrom(start);
    if (!(distance >= spec.min_distance && distance <= spec.max_distance)) continue;
    house.world.Reset({start, yaw});
    const Rollout rollout = RunExpert(&house.world, GeodesicField(house.expert_graph, goal));
    if (!rollout.stopped || field.DistanceFrom(rollout.positions.back()) >= 3.0) {
      ++split.rejected_paths;
      continue;
    }
    const std::vector<Vec2> path = GeodesicField(house.expert_graph, goal).PathFrom(start);
    const uint64_t trajectory = spec.id_base + static_cast<uint64_t>(++split.paths);
    const std::vector<std::string> instructions =
        GenerateInstructions(house.plan, path, yaw, rng(), {kInstructionsPerPath});
    GroundTruth gt;
    gt.actions = rollout.actions;
    gt.locations = rollout.positions;
    for (Action a : gt.actions) gt.forward_steps += a == Action::kMoveForward;
    for (const std::string& text : instructions) {
      if (static_cast<int>(split.episodes.size()) == spec.episodes) break;
      Episode e;
      e.episode_id = next_episode++;
      e.trajectory_id = trajectory;
      e.house_seed = spec.houses[hi];
      e.start = {start, yaw};
      e.goal = goal;
      e.geodesic_distance = distance;
      e.reference_path = path;
      e.instruction = text;
      split.ground_truth[e.episode_id] = gt;
      split.episodes.push_back(std::move(e));
    }
    if (progress) progress(split.paths, wanted);
  }
  return split;
}

}  // namespace anyact::sim::nav
