#pragma once
// Episodes on disk in VLN-CE's layout: {dir}/{split}/{split}.json with the episodes and the
// instruction vocabulary, and {dir}/{split}/{split}_gt.json with the expert's actions and
// locations by episode id. Positions are [x, y] metres in the plan's frame, rotations a yaw.

#include <map>
#include <string>
#include <vector>

#include "sim_clients/planar_nav/episodes.h"
#include "sim_clients/planar_nav/evaluate.h"

namespace anyact::sim::nav {

// A word-level tokenizer: 0 is <PAD>, 1 is <UNK>, then words by falling frequency.
class Vocabulary {
 public:
  static Vocabulary Build(const std::vector<Episode>& episodes);
  explicit Vocabulary(std::vector<std::string> words = {"<PAD>", "<UNK>"});
  // Token ids of the instruction's words, padded with 0 to pad_to (VLN-CE pads to 200).
  std::vector<int> Encode(const std::string& text, size_t pad_to = 200) const;
  const std::vector<std::string>& words() const { return words_; }

 private:
  std::vector<std::string> words_;
  std::map<std::string, int> index_;
};

void WriteSplit(const Split& split, const Vocabulary& vocab, const std::string& dir);
// One scored episode of `anyact eval nav --trajectories`.
struct TrajectoryRecord {
  std::string agent, protocol;
  const Episode* episode = nullptr;
  Trajectory trajectory;
  EpisodeMetrics metrics;
};
// {"split", "runs": [{"agent", "protocol", "episodes": [{"episode_id", "trajectory_id",
// "stop_called", "positions": [[x, y]...], "geodesic_distance": [...], "metrics": {...}}]}]},
// one run per agent and protocol in the order given: what an outside tool needs, with the split's
// reference paths, to recompute every metric. Throws core::RuntimeError naming the file.
void WriteTrajectories(const std::string& path, const std::string& split,
                       const std::vector<TrajectoryRecord>& records);
// Throws core::RuntimeError naming the file, and the key when a field is missing or malformed.
Split ReadSplit(const std::string& dir, const std::string& name, Vocabulary* vocab = nullptr);

}  // namespace anyact::sim::nav
