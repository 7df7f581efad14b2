#include "embodiments/sdk/reply_matcher.h"

#include <string>

#include "core/error.h"

namespace anyact::embodiments::sdk {

void ReplyMatcher::Sent(const RequestKey& key) {
  if (key.embodiment_id != embodiment_id_) {
    throw core::RuntimeError("reply matcher of embodiment " + std::to_string(embodiment_id_) +
                             ": request sent for embodiment " + std::to_string(key.embodiment_id));
  }
  // Ids that do not grow would make an old reply look like the new one's.
  if (key.request_id <= last_request_id_) {
    throw core::RuntimeError("reply matcher of embodiment " + std::to_string(embodiment_id_) +
                             ": request id " + std::to_string(key.request_id) +
                             " does not grow (last " + std::to_string(last_request_id_) + ")");
  }
  last_request_id_ = key.request_id;
  outstanding_ = key;
}

ReplyVerdict ReplyMatcher::Match(const RequestKey& reply) {
  if (reply.embodiment_id != embodiment_id_) {
    ++counts_.foreign;
    return ReplyVerdict::kForeign;
  }
  if (outstanding_ && reply == *outstanding_) {
    ++counts_.accepted;
    last_accepted_ = reply;
    outstanding_.reset();
    return ReplyVerdict::kAccepted;
  }
  // A duplicate, or an id this client never sent (e.g. for a previous run of the process).
  if ((last_accepted_ && reply == *last_accepted_) || reply.request_id == 0 ||
      reply.request_id > last_request_id_) {
    ++counts_.unsolicited;
    return ReplyVerdict::kUnsolicited;
  }
  // Sent by us, but not what we wait for: older id, or an echo with the wrong step or episode.
  ++counts_.stale;
  return ReplyVerdict::kStale;
}

}  // namespace anyact::embodiments::sdk
