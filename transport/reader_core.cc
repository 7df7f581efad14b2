#include "transport/reader_core.h"

namespace anyact::transport::detail {

void ReaderCoreBase::Reject(const std::string& why) {
  rejected_.fetch_add(1, std::memory_order_relaxed);
  uint64_t suppressed = 0;
  if (reject_log_.Allow(&suppressed)) {
    core::LogWarn("{}: rejected a sample: {}{}", topic_, why,
                  suppressed ? fmt::format(" ({} more since the last report)", suppressed) : "");
  }
}

void ReaderCoreBase::SetLiveliness(int alive_writers) {
  alive_.store(alive_writers, std::memory_order_relaxed);
  std::lock_guard lock(cb_mutex_);
  if (on_liveliness_) on_liveliness_(alive_writers);
}

void ReaderCoreBase::SetMatched(int matched_writers) {
  matched_.store(matched_writers, std::memory_order_relaxed);
}

void ReaderCoreBase::SetLivelinessCallback(std::function<void(int)> cb) {
  std::lock_guard lock(cb_mutex_);
  on_liveliness_ = std::move(cb);
}

ReaderStats ReaderCoreBase::Stats() const {
  ReaderStats s;
  s.received = received_.load();
  s.rejected = rejected_.load();
  s.dropped = dropped_.load();
  s.deadline_missed = deadline_missed_.load();
  s.alive_writers = alive_.load();
  s.matched_writers = matched_.load();
  return s;
}

}  // namespace anyact::transport::detail
