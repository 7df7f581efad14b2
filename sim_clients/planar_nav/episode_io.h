#pragma once
// Episodes on disk in VLN-CE's layout: {dir}/{split}/{split}.json with the episodes and the
// instruction vocabulary, and {dir}/{split}/{split}_gt.json with the expert's actions and
// locations by episode id. Positions are [x, y] metres in the plan's frame, rotations a yaw.

#include <map>
#include <string>
#include <vector>

#include "sim_clients/planar_nav/episodes.h"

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
// Throws core::RuntimeError naming the file, and the key when a field is missing or malformed.
Split ReadSplit(const std::string& dir, const std::string& name, Vocabulary* vocab = nullptr);

}  // namespace anyact::sim::nav
