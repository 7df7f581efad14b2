#pragma once
// A word-level tokenizer over the simulators' instruction vocabulary (the project's stand-in for
// T5's tokenizer). No libtorch here.
//
//   WordTokenizer tok = WordTokenizer::Build(instructions);
//   std::vector<int64_t> ids = tok.Encode("Walk to the kitchen.", 24);   // [begin, w..., pad...]

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace anyact::learning::lam {

class WordTokenizer {
 public:
  static constexpr int64_t kPad = 0;
  static constexpr int64_t kUnknown = 1;
  static constexpr int64_t kBegin = 2;  // always first, so no sequence is all padding
  static constexpr int64_t kFirstWord = 3;

  // Words seen at least min_count times, in sorted order (ids do not depend on input order).
  static WordTokenizer Build(const std::vector<std::string>& texts, int min_count = 1);
  // Lower-case runs of letters and digits; everything else separates words.
  static std::vector<std::string> Words(const std::string& text);

  // Exactly max_len ids: kBegin, the words (unknown -> kUnknown, cut at max_len), then kPad.
  std::vector<int64_t> Encode(const std::string& text, int max_len) const;
  int64_t size() const { return kFirstWord + static_cast<int64_t>(words_.size()); }
  const std::vector<std::string>& words() const { return words_; }

  // One word per line. Load throws core::RuntimeError naming the path.
  void Save(const std::string& path) const;
  static WordTokenizer Load(const std::string& path);

 private:
  std::vector<std::string> words_;
  std::map<std::string, int64_t> ids_;
};

}  // namespace anyact::learning::lam
