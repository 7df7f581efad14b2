#include "learning/lam/word_tokenizer.h"

#include <cctype>
#include <fstream>

#include "core/error.h"

namespace anyact::learning::lam {

std::vector<std::string> WordTokenizer::Words(const std::string& text) {
  std::vector<std::string> words;
  std::string word;
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (std::isalnum(u)) {
      word.push_back(static_cast<char>(std::tolower(u)));
    } else if (!word.empty()) {
      words.push_back(std::move(word));
      word.clear();
    }
  }
  if (!word.empty()) words.push_back(std::move(word));
  return words;
}

WordTokenizer WordTokenizer::Build(const std::vector<std::string>& texts, int min_count) {
  std::map<std::string, int> counts;
  for (const std::string& t : texts)
    for (const std::string& w : Words(t)) ++counts[w];
  WordTokenizer tok;
  for (const auto& [w, n] : counts) {
    if (n < min_count) continue;
    tok.ids_[w] = tok.size();
    tok.words_.push_back(w);
  }
  return tok;
}

std::vector<int64_t> WordTokenizer::Encode(const std::string& text, int max_len) const {
  std::vector<int64_t> ids;
  if (max_len < 1) return ids;
  ids.reserve(max_len);
  ids.push_back(kBegin);
  for (const std::string& w : Words(text)) {
    if (static_cast<int>(ids.size()) == max_len) break;
    const auto it = ids_.find(w);
    ids.push_back(it == ids_.end() ? kUnknown : it->second);
  }
  ids.resize(max_len, kPad);
  return ids;
}

void WordTokenizer::Save(const std::string& path) const {
  std::ofstream out(path);
  for (const std::string& w : words_) out << w << '\n';
  if (!out) throw core::RuntimeError(path + ": cannot write the vocabulary");
}

WordTokenizer WordTokenizer::Load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw core::RuntimeError(path + ": cannot read the vocabulary");
  WordTokenizer tok;
  std::string w;
  while (std::getline(in, w)) {
    if (w.empty()) continue;
    if (tok.ids_.count(w) || Words(w) != std::vector<std::string>{w})
      throw core::RuntimeError(path + ": bad or repeated vocabulary entry '" + w + "'");
    tok.ids_[w] = tok.size();
    tok.words_.push_back(w);
  }
  return tok;
}

}  // namespace anyact::learning::lam
