#include "embodiments/sdk/deadline_watchdog.h"

namespace anyact::embodiments::sdk {

void DeadlineWatchdog::RequestSent(int64_t now_ns) {
  if (state_ == WatchdogState::kIdle) {
    state_ = WatchdogState::kWaiting;
    waiting_since_ns_ = now_ns;
  }
  sent_ns_ = now_ns;
}

void DeadlineWatchdog::ReplyAccepted(int64_t now_ns) {
  last_reply_ns_ = now_ns;
  state_ = WatchdogState::kIdle;
}

WatchdogState DeadlineWatchdog::Poll(int64_t now_ns) {
  // A reply exactly at the deadline is still in time; one later is not.
  if (state_ == WatchdogState::kWaiting && now_ns - waiting_since_ns_ > params_.deadline_ns) {
    state_ = WatchdogState::kHolding;
    ++outages_;
  }
  return state_;
}

bool DeadlineWatchdog::ShouldResend(int64_t now_ns) const {
  return state_ == WatchdogState::kHolding && now_ns - sent_ns_ >= params_.resend_ns;
}

}  // namespace anyact::embodiments::sdk
