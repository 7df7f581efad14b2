#pragma once
// Which replies a client may execute: exactly the one for its outstanding request. A reply for
// another embodiment, episode, step or request id is never executed, and is counted by reason
// (a late reply must never be executed at a later step). Pure logic: no DDS, no clocks.

#include <cstdint>
#include <optional>

namespace anyact::embodiments::sdk {

struct RequestKey {
  uint32_t embodiment_id = 0;
  uint64_t episode_id = 0;
  uint32_t step = 0;
  uint64_t request_id = 0;
  bool operator==(const RequestKey&) const = default;
};

enum class ReplyVerdict {
  kAccepted,     // the outstanding request's reply: execute it
  kForeign,      // another embodiment's reply (shared topic): ignored, not an error
  kStale,        // this embodiment's, for a request it sent but no longer waits for: an older
                 // request id, step or episode (replaced or cancelled)
  kUnsolicited,  // this embodiment's, for no request it sent (an id above the last sent), or a
                 // duplicate of the last accepted reply
};

struct MatcherCounts {
  uint64_t accepted = 0, foreign = 0, stale = 0, unsolicited = 0;
};

class ReplyMatcher {
 public:
  explicit ReplyMatcher(uint32_t embodiment_id) : embodiment_id_(embodiment_id) {}
  // Registers a new request; it replaces any outstanding one (whose reply becomes stale).
  // Request ids must grow: a non-increasing id, or a key of another embodiment, throws
  // core::RuntimeError (a runner bug).
  void Sent(const RequestKey& key);
  // Judges a reply and counts it. An accepted reply clears the outstanding request.
  ReplyVerdict Match(const RequestKey& reply);
  void Cancel() { outstanding_.reset(); }  // an episode ended with a request in flight
  const std::optional<RequestKey>& outstanding() const { return outstanding_; }
  const MatcherCounts& counts() const { return counts_; }

 private:
  uint32_t embodiment_id_;
  std::optional<RequestKey> outstanding_;
  uint64_t last_request_id_ = 0;
  std::optional<RequestKey> last_accepted_;  // to tell a duplicate from a stale reply
  MatcherCounts counts_;
};

}  // namespace anyact::embodiments::sdk
