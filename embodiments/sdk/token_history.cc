#include "embodiments/sdk/token_history.h"

#include <string>

#include "core/error.h"

namespace anyact::embodiments::sdk {

TokenHistory::TokenHistory(int k) : k_(k) {
  if (k < 1) throw core::ConfigError("token history", "k", std::to_string(k), "must be >= 1");
}

void TokenHistory::Add(uint32_t step, const msg::Tokens& tokens) {
  if (!past_.empty() && past_.back().first > step) return;  // older than what is kept: late
  if (!past_.empty() && past_.back().first == step) past_.pop_back();  // a step replied again
  past_.emplace_back(step, tokens);
  // Later requests ask for steps >= step + 1 - k: keep the newest entry at or before that.
  const int64_t oldest_needed = int64_t(step) + 1 - k_;
  while (past_.size() > 1 && int64_t(past_[1].first) <= oldest_needed) past_.pop_front();
}

std::optional<msg::Tokens> TokenHistory::For(uint32_t step) const {
  const int64_t want = int64_t(step) - k_;
  std::optional<msg::Tokens> found;
  for (const auto& [s, tokens] : past_) {
    if (int64_t(s) > want) break;
    found = tokens;
  }
  return found;
}

}  // namespace anyact::embodiments::sdk
