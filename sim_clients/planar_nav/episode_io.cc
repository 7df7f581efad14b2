#include "sim_clients/planar_nav/episode_io.h"

#include <algorithm>
#include <filesystem>
#include <fstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "sim_clients/planar_nav/instructions.h"

namespace anyact::sim::nav {
namespace {

using nlohmann::json;

json Point(Vec2 p) { return json::array({p.x, p.y}); }

json Points(const std::vector<Vec2>& ps) {
  json a = json::array();
  for (Vec2 p : ps) a.push_back(Point(p));
  return a;
}

// Reads one field, naming the file and the key when it is missing or of the wrong type.
template <typename T>
T Get(const json& j, const char* key, const std::string& file) {
  if (!j.contains(key)) throw core::RuntimeError(fmt::format("{}: missing key '{}'", file, key));
  try {
    return j.at(key).get<T>();
  } catch (const json::exception& e) {
    throw core::RuntimeError(fmt::format("{}: key '{}': {}", file, key, e.what()));
  }
}

Vec2 ToPoint(const json& j, const std::string& file) {
  if (!j.is_array() || j.size() != 2 || !j[0].is_number() || !j[1].is_number()) {
    throw core::RuntimeError(fmt::format("{}: a position is not [x, y]: {}", file, j.dump()));
  }
  return {j[0].get<double>(), j[1].get<double>()};
}

std::vector<Vec2> ToPoints(const json& j, const char* key, const std::string& file) {
  std::vector<Vec2> out;
  for (const json& p : Get<json>(j, key, file)) out.push_back(ToPoint(p, file));
  return out;
}

json Load(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw core::RuntimeError(path + ": cannot open");
  try {
    return json::parse(f);
  } catch (const json::parse_error& e) {
    throw core::RuntimeError(fmt::format("{}: not valid JSON: {}", path, e.what()));
  }
}

void Save(const std::string& path, const json& j) {
  std::ofstream f(path);
  f << j.dump();
  if (!f) throw core::RuntimeError(path + ": cannot write");
}

}  // namespace

Vocabulary::Vocabulary(std::vector<std::string> words) : words_(std::move(words)) {
  for (size_t i = 0; i < words_.size(); ++i) index_[words_[i]] = static_cast<int>(i);
}

Vocabulary Vocabulary::Build(const std::vector<Episode>& episodes) {
  std::map<std::string, int> counts;
  for (const Episode& e : episodes) {
    for (const std::string& w : Words(e.instruction)) ++counts[w];
  }
  std::vector<std::pair<std::string, int>> sorted(counts.begin(), counts.end());
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const auto& a, const auto& b) { return a.second > b.second; });
  std::vector<std::string> words = {"<PAD>", "<UNK>"};
  for (const auto& [w, n] : sorted) words.push_back(w);
  return Vocabulary(std::move(words));
}

std::vector<int> Vocabulary::Encode(const std::string& text, size_t pad_to) const {
  std::vector<int> tokens;
  for (const std::string& w : Words(text)) {
    auto it = index_.find(w);
    tokens.push_back(it == index_.end() ? 1 : it->second);
  }
  if (tokens.size() < pad_to) tokens.resize(pad_to, 0);
  return tokens;
}

void WriteSplit(const Split& split, const Vocabulary& vocab, const std::string& dir) {
  const std::filesystem::path folder = std::filesystem::path(dir) / split.name;
  std::filesystem::create_directories(folder);
  json episodes = json::array();
  json gt = json::object();
  for (const Episode& e : split.episodes) {
    episodes.push_back({
        {"episode_id", e.episode_id},
        {"trajectory_id", e.trajectory_id},
        {"scene_id", fmt::format("house_{}", e.house_seed)},
        {"house_seed", e.house_seed},
        {"start_position", Point(e.start.position)},
        {"start_rotation", e.start.yaw},
        {"info", {{"geodesic_distance", e.geodesic_distance}}},
        {"goals", json::array({{{"position", Point(e.goal)}, {"radius", 3.0}}})},
        {"reference_path", Points(e.reference_path)},
        {"instruction",
         {{"instruction_text", e.instruction},
          {"instruction_tokens", vocab.Encode(e.instruction)}}},
    });
    const GroundTruth& g = split.ground_truth.at(e.episode_id);
    json actions = json::array();
    for (Action a : g.actions) actions.push_back(static_cast<int>(a));
    gt[std::to_string(e.episode_id)] = {{"actions", actions},
                                        {"locations", Points(g.locations)},
                                        {"forward_steps", g.forward_steps}};
  }
  Save((folder / (split.name + ".json")).string(),
       {{"episodes", episodes}, {"instruction_vocab", {{"word_list", vocab.words()}}}});
  Save((folder / (split.name + "_gt.json")).string(), gt);
}

void WriteTrajectories(const std::string& path, const std::string& split,
                       const std::vector<TrajectoryRecord>& records) {
  json runs = json::array();
  for (const TrajectoryRecord& r : records) {
    if (runs.empty() || runs.back()["agent"] != r.agent || runs.back()["protocol"] != r.protocol)
      runs.push_back({{"agent", r.agent}, {"protocol", r.protocol}, {"episodes", json::array()}});
    const EpisodeMetrics& m = r.metrics;
    runs.back()["episodes"].push_back({{"episode_id", r.episode->episode_id},
                                       {"trajectory_id", r.episode->trajectory_id},
                                       {"stop_called", r.trajectory.stop_called},
                                       {"positions", Points(r.trajectory.positions)},
                                       {"geodesic_distance", r.trajectory.geodesic},
                                       {"metrics",
                                        {{"ne", m.navigation_error},
                                         {"sr", m.success},
                                         {"osr", m.oracle_success},
                                         {"tl", m.trajectory_length},
                                         {"spl", m.spl},
                                         {"ndtw", m.ndtw},
                                         {"sdtw", m.sdtw},
                                         {"steps", m.steps_taken}}}});
  }
  Save(path, {{"split", split}, {"runs", runs}});
}

Split ReadSplit(const std::string& dir, const std::string& name, Vocabulary* vocab) {
  const std::filesystem::path folder = std::filesystem::path(dir) / name;
  const std::string file = (folder / (name + ".json")).string();
  const std::string gt_file = (folder / (name + "_gt.json")).string();
  const json root = Load(file), gt = Load(gt_file);
  Split split;
  split.name = name;
  for (const json& j : Get<json>(root, "episodes", file)) {
    Episode e;
    e.episode_id = Get<uint64_t>(j, "episode_id", file);
    e.trajectory_id = Get<uint64_t>(j, "trajectory_id", file);
    e.house_seed = Get<uint64_t>(j, "house_seed", file);
    e.start = {ToPoint(Get<json>(j, "start_position", file), file),
               Get<double>(j, "start_rotation", file)};
    e.geodesic_distance = Get<double>(Get<json>(j, "info", file), "geodesic_distance", file);
    const json goals = Get<json>(j, "goals", file);
    if (!goals.is_array() || goals.empty()) throw core::RuntimeError(file + ": 'goals' is empty");
    e.goal = ToPoint(Get<json>(goals[0], "position", file), file);
    e.reference_path = ToPoints(j, "reference_path", file);
    e.instruction = Get<std::string>(Get<json>(j, "instruction", file), "instruction_text", file);
    const std::string id = std::to_string(e.episode_id);
    if (!gt.contains(id)) throw core::RuntimeError(fmt::format("{}: no episode {}", gt_file, id));
    GroundTruth g;
    for (int a : Get<std::vector<int>>(gt[id], "actions", gt_file)) {
      if (a < 0 || a > 3)
        throw core::RuntimeError(fmt::format("{}: action {} in {}", gt_file, a, id));
      g.actions.push_back(static_cast<Action>(a));
    }
    g.locations = ToPoints(gt[id], "locations", gt_file);
    g.forward_steps = Get<int>(gt[id], "forward_steps", gt_file);
    split.ground_truth[e.episode_id] = std::move(g);
    split.episodes.push_back(std::move(e));
  }
  if (vocab) {
    *vocab = Vocabulary(Get<std::vector<std::string>>(Get<json>(root, "instruction_vocab", file),
                                                      "word_list", file));
  }
  return split;
}

}  // namespace anyact::sim::nav
