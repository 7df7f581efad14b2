#pragma once
// The history a request carries: the latent tokens the policy predicted for the observation k
// steps earlier, i.e. its estimate of the frame pair (o_t-k, o_t), which is what `anyact label`
// writes as history for training (k: the LAM's window at the robot's rate). Sending the previous
// step's tokens instead shows the policy a pair one step old at serving but k steps old in
// training. Pure logic: no clocks.

#include <cstdint>
#include <deque>
#include <optional>
#include <utility>

#include "transport/messages.h"

namespace anyact::embodiments::sdk {

class TokenHistory {
 public:
  explicit TokenHistory(int k);  // throws core::ConfigError for k < 1
  // The tokens replied to the observation of `step` (steps arrive in increasing order).
  void Add(uint32_t step, const msg::Tokens& tokens);  // an older step than the last is ignored
  // The history for a request at `step`: the newest tokens of a step <= step - k, or none.
  std::optional<msg::Tokens> For(uint32_t step) const;
  void Reset() { past_.clear(); }
  int k() const { return k_; }

 private:
  int k_;
  std::deque<std::pair<uint32_t, msg::Tokens>> past_;  // oldest first
};

}  // namespace anyact::embodiments::sdk
