#include "sim_clients/planar_nav/evaluate.h"

#include <algorithm>
#include <cctype>
#include <limits>
#include <random>
#include <string_view>

#include "sim_clients/planar_nav/expert.h"
#include "sim_clients/planar_nav/instruction_grammar.h"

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

namespace {

std::string Lower(std::string_view text) {
  std::string out(text);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// Where the last whole-word occurrence of `phrase` ends in `text`, or 0 when there is none.
size_t LastEnd(const std::string& text, const std::string& phrase) {
  const auto word = [&](size_t i) {
    return i < text.size() && std::isalpha(static_cast<unsigned char>(text[i]));
  };
  for (size_t at = text.rfind(phrase); at != std::string::npos;
       at = at == 0 ? std::string::npos : text.rfind(phrase, at - 1)) {
    const size_t end = at + phrase.size();
    if ((at == 0 || !word(at - 1)) && !word(end)) return end;
  }
  return 0;
}

// A furniture name and its synonyms, lower case.
std::vector<std::string> Phrases(const std::string& name) {
  std::vector<std::string> out = {Lower(name)};
  const auto slot = instruction::Slots().find(name);
  if (slot == instruction::Slots().end()) return out;
  const std::string& alternatives = slot->second;
  for (size_t i = 0, j; i <= alternatives.size(); i = j + 1) {
    j = std::min(alternatives.find('|', i), alternatives.size());
    if (j > i) out.push_back(Lower(alternatives.substr(i, j - i)));
  }
  return out;
}

}  // namespace

std::optional<Vec2> LastNamedObject(const NavGraph& graph, const std::string& instruction,
                                    Vec2 start) {
  const FloorPlan& plan = graph.plan();
  const std::string text = Lower(instruction);
  std::string last;  // the furniture type named last
  size_t last_end = 0;
  for (const Furniture& f : plan.furniture) {
    for (const std::string& phrase : Phrases(f.name)) {
      const size_t end = LastEnd(text, phrase);
      if (end > last_end) last_end = end, last = f.name;
    }
  }
  if (last.empty()) return std::nullopt;
  const GeodesicField from_start(graph, start);
  std::optional<Vec2> best;
  double best_distance = std::numeric_limits<double>::infinity();
  for (const Furniture& f : plan.furniture) {
    if (f.name != last) continue;
    const Vec2 near = graph.PushOut(f.center);
    const double d = from_start.DistanceFrom(near);
    if (d < best_distance) best_distance = d, best = near;
  }
  return best;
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
  return Score(std::move(in), trajectory);
}

EpisodeMetrics Evaluator::RunLastNamedObject(const Episode& episode, const GroundTruth& gt,
                                             Trajectory* trajectory) {
  House& house = HouseOf(episode.house_seed);
  const GeodesicField field(house.graph, episode.goal);
  EpisodeInput in;
  in.geodesic = [&field](Vec2 p) { return field.DistanceFrom(p); };
  in.reference_path = gt.locations;
  const std::optional<Vec2> target =
      LastNamedObject(house.graph, episode.instruction, episode.start.position);
  if (!target) {
    in.positions = {episode.start.position};
    in.stop_called = true;
    return Score(std::move(in), trajectory);
  }
  house.world.Reset(episode.start);
  ExpertParams ep;
  ep.max_steps = params_.max_steps;
  const Rollout r = RunExpert(&house.world, GeodesicField(house.expert_graph, *target), ep);
  in.positions = r.positions;
  in.stop_called = r.stopped;
  return Score(std::move(in), trajectory);
}

EpisodeMetrics Evaluator::Score(EpisodeInput in, Trajectory* trajectory) const {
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
