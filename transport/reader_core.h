#pragma once
// The vendor-neutral half of a reader: backends hand it converted samples from their own threads;
// it validates, counts, logs rejects with a rate limit, and either calls the user's callback or
// queues the sample for Take().

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include "core/clock.h"
#include "core/log.h"
#include "core/status.h"
#include "transport/validate.h"

namespace anyact::transport {

struct ReaderStats {
  uint64_t received = 0;         // valid samples delivered
  uint64_t rejected = 0;         // invalid or malformed samples dropped
  uint64_t dropped = 0;          // valid samples pushed out of a full queue
  uint64_t deadline_missed = 0;  // per-instance deadline misses
  int alive_writers = 0;         // writers whose liveliness is asserted
  int matched_writers = 0;
};

namespace detail {

class ReaderCoreBase {
 public:
  explicit ReaderCoreBase(std::string topic) : topic_(std::move(topic)) {}
  virtual ~ReaderCoreBase() = default;

  // A sample that could not be converted or failed validation; logged with a rate limit.
  void Reject(const std::string& why);
  void SetLiveliness(int alive_writers);
  void SetMatched(int matched_writers);
  void DeadlineMissed() { deadline_missed_.fetch_add(1, std::memory_order_relaxed); }
  void SetLivelinessCallback(std::function<void(int)> cb);

  ReaderStats Stats() const;
  const std::string& topic() const { return topic_; }

 protected:
  std::string topic_;
  std::atomic<uint64_t> received_{0}, rejected_{0}, dropped_{0}, deadline_missed_{0};
  std::atomic<int> alive_{0}, matched_{0};
  core::RateLimiter reject_log_;
  std::mutex cb_mutex_;
  std::function<void(int)> on_liveliness_;
};

template <typename T>
class ReaderCore : public ReaderCoreBase {
 public:
  ReaderCore(std::string topic, std::function<void(const T&)> on_data, size_t queue_limit)
      : ReaderCoreBase(std::move(topic)), on_data_(std::move(on_data)), limit_(queue_limit) {}

  // Called by a backend thread for every sample it converted.
  void Deliver(T&& sample) {
    if (core::Status s = msg::Validate(sample); !s.ok()) {
      Reject(s.message());
      return;
    }
    received_.fetch_add(1, std::memory_order_relaxed);
    if (on_data_) {
      on_data_(sample);
      return;
    }
    {
      std::lock_guard lock(mutex_);
      queue_.push_back(std::move(sample));
      if (queue_.size() > limit_) {
        queue_.pop_front();
        dropped_.fetch_add(1, std::memory_order_relaxed);
      }
    }
    cv_.notify_one();
  }

  size_t Take(std::vector<T>* out, size_t max) {
    std::lock_guard lock(mutex_);
    size_t n = 0;
    while (!queue_.empty() && n < max) {
      out->push_back(std::move(queue_.front()));
      queue_.pop_front();
      ++n;
    }
    return n;
  }

  bool Wait(core::Duration timeout) {
    std::unique_lock lock(mutex_);
    return cv_.wait_for(lock, timeout, [&] { return !queue_.empty(); });
  }

 private:
  std::function<void(const T&)> on_data_;
  size_t limit_;
  std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<T> queue_;
};

}  // namespace detail
}  // namespace anyact::transport
