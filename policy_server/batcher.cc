#include "policy_server/batcher.h"

#include <algorithm>
#include <limits>
#include <string>
#include <utility>

#include "core/error.h"

namespace anyact::policy_server {
namespace {

constexpr int kMaxBatchLimit = 256;

// Saturates so a huge --max-wait-us means "never by time" instead of wrapping to the past.
int64_t SaturatingAdd(int64_t a, int64_t b) {
  if (b > 0 && a > std::numeric_limits<int64_t>::max() - b) {
    return std::numeric_limits<int64_t>::max();
  }
  return a + b;
}

}  // namespace

Batcher::Batcher(const BatcherParams& params) : params_(params) {
  if (params.max_batch < 1 || params.max_batch > kMaxBatchLimit) {
    throw core::ConfigError("policy server", "--max-batch", std::to_string(params.max_batch),
                            "must be in 1.." + std::to_string(kMaxBatchLimit));
  }
  if (params.max_wait_ns < 0) {
    // The flag is in microseconds; show the value the user typed when it is a whole number.
    const std::string value = params.max_wait_ns % 1000 == 0
                                  ? std::to_string(params.max_wait_ns / 1000)
                                  : std::to_string(params.max_wait_ns) + " ns";
    throw core::ConfigError("policy server", "--max-wait-us", value, "must be >= 0");
  }
  if (params.active_window_ns < 0) {
    throw core::ConfigError("policy server", "--active-window-ms",
                            std::to_string(params.active_window_ns / 1'000'000), "must be >= 0");
  }
}

void Batcher::Push(msg::Observation observation, int64_t now_ns) {
  ++counts_.queued;
  const uint32_t id = observation.embodiment_id;
  if (params_.active_window_ns > 0) {
    std::erase_if(last_seen_,
                  [&](const auto& e) { return now_ns - e.second > params_.active_window_ns; });
    last_seen_[id] = now_ns;
  }
  auto it = queue_.find(id);
  if (it != queue_.end()) {
    ++counts_.replaced;
    it->second.request = QueuedRequest{std::move(observation), now_ns};
    return;
  }
  queue_.emplace(id, Slot{QueuedRequest{std::move(observation), now_ns}, now_ns, next_seq_++});
}

bool Batcher::Drop(uint32_t embodiment_id) {
  last_seen_.erase(embodiment_id);
  if (queue_.erase(embodiment_id) == 0) return false;
  ++counts_.dropped;
  return true;
}

std::vector<const Batcher::Slot*> Batcher::OldestFirst() const {
  std::vector<const Slot*> slots;
  slots.reserve(queue_.size());
  for (const auto& [id, slot] : queue_) slots.push_back(&slot);
  std::sort(slots.begin(), slots.end(), [](const Slot* a, const Slot* b) {
    return std::pair(a->since_ns, a->seq) < std::pair(b->since_ns, b->seq);
  });
  return slots;
}

bool Batcher::AllActiveQueued(int64_t now_ns) const {
  if (params_.active_window_ns == 0 || queue_.empty()) return false;
  for (const auto& [id, seen] : last_seen_) {
    if (now_ns - seen <= params_.active_window_ns && !queue_.count(id)) return false;
  }
  return true;
}

std::vector<QueuedRequest> Batcher::Pop(int64_t now_ns) {
  std::vector<QueuedRequest> batch;
  if (queue_.empty()) return batch;
  const std::vector<const Slot*> slots = OldestFirst();
  const bool full = slots.size() >= static_cast<size_t>(params_.max_batch);
  if (!full && now_ns - slots.front()->since_ns < params_.max_wait_ns && !AllActiveQueued(now_ns))
    return batch;
  const size_t n = std::min(slots.size(), static_cast<size_t>(params_.max_batch));
  batch.reserve(n);
  for (size_t i = 0; i < n; ++i) {
    const uint32_t id = slots[i]->request.observation.embodiment_id;
    auto node = queue_.extract(id);
    batch.push_back(std::move(node.mapped().request));
  }
  ++counts_.batches;
  counts_.batched += n;
  return batch;
}

std::optional<int64_t> Batcher::NextDeadline(int64_t now_ns) const {
  if (queue_.empty()) return std::nullopt;
  if (AllActiveQueued(now_ns)) return now_ns;
  const std::vector<const Slot*> slots = OldestFirst();
  int64_t due = SaturatingAdd(slots.front()->since_ns, params_.max_wait_ns);
  // Full since the max_batch-th slot arrived: due then, not at the oldest's wait.
  if (slots.size() >= static_cast<size_t>(params_.max_batch)) {
    due = std::min(due, slots[params_.max_batch - 1]->since_ns);
  }
  return due;
}

}  // namespace anyact::policy_server
