#pragma once
// The server's request queue: at most one outstanding request per embodiment (a newer one
// replaces an older one still queued, and that is counted), and batches of up to max_batch
// requests, released when full, when the oldest has waited max_wait, or (with an active window)
// as soon as every robot seen within the window has a request queued: a lone robot, or robots
// in step, do not wait for others that are not coming. Time is an input (ns of a
// steady clock), so tests need no DDS and no sleeps. Not thread-safe: the server locks around it.

#include <cstdint>
#include <map>
#include <optional>
#include <vector>

#include "transport/messages.h"

namespace anyact::policy_server {

struct BatcherParams {
  int max_batch = 8;
  int64_t max_wait_ns = 2'000'000;
  int64_t active_window_ns = 0;  // 0: a partial batch always waits for max_wait
};

struct QueuedRequest {
  msg::Observation observation;
  int64_t arrived_ns = 0;
};

struct BatcherCounts {
  uint64_t queued = 0, replaced = 0, dropped = 0, batches = 0, batched = 0;
};

class Batcher {
 public:
  explicit Batcher(const BatcherParams& params);  // throws core::ConfigError for bad params
  // Queues a request; replaces (and counts) a queued one of the same embodiment. The replacement
  // keeps the slot's place and first arrival, so a robot that re-requests faster than max_wait
  // is not starved; its QueuedRequest::arrived_ns is its own arrival (for queue latency).
  void Push(msg::Observation observation, int64_t now_ns);
  // Drops the queued request of an embodiment that went away (counted); false if none.
  bool Drop(uint32_t embodiment_id);
  // A batch when max_batch requests wait, the oldest has waited max_wait, or every robot seen
  // within the active window has one queued; else empty. Oldest first.
  std::vector<QueuedRequest> Pop(int64_t now_ns);
  // When the next batch is due: the oldest arrival + max_wait, the time it became full if that
  // is earlier, or now when every active robot is queued (nullopt when empty).
  std::optional<int64_t> NextDeadline(int64_t now_ns) const;
  size_t depth() const { return queue_.size(); }
  const BatcherCounts& counts() const { return counts_; }

 private:
  struct Slot {
    QueuedRequest request;
    int64_t since_ns = 0;  // first arrival of this embodiment's slot, kept on replacement
    uint64_t seq = 0;      // push order of the slot, to break arrival ties
  };
  std::vector<const Slot*> OldestFirst() const;
  bool AllActiveQueued(int64_t now_ns) const;

  BatcherParams params_;
  std::map<uint32_t, Slot> queue_;         // by embodiment id
  std::map<uint32_t, int64_t> last_seen_;  // each robot's last request, within the window
  BatcherCounts counts_;
  uint64_t next_seq_ = 0;
};

}  // namespace anyact::policy_server
