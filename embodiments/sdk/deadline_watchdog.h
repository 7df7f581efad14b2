#pragma once
// The client's deadline on the server: when no accepted reply has come within `deadline` of the
// request, the robot holds (arms keep pose and gripper, navigation stays put) and the request is
// sent again every `resend` until a server answers; then it resumes. Time is an input (ns of a
// steady clock), so tests need no sleeps.

#include <cstdint>

namespace anyact::embodiments::sdk {

struct WatchdogParams {
  int64_t deadline_ns = 500'000'000;  // a reply later than this after its request means hold
  int64_t resend_ns = 1'000'000'000;  // while holding, re-request this often
};

enum class WatchdogState { kIdle, kWaiting, kHolding };

class DeadlineWatchdog {
 public:
  explicit DeadlineWatchdog(const WatchdogParams& params = {}) : params_(params) {}
  // A request (or a resend) went out. The deadline runs from the first unanswered send, so a
  // runner that re-requests faster than the deadline still holds when the server is gone.
  void RequestSent(int64_t now_ns);
  void ReplyAccepted(int64_t now_ns);  // the outstanding request was answered: resume
  // kHolding once the deadline has passed with no reply (counts one hold episode per outage).
  WatchdogState Poll(int64_t now_ns);
  // True when holding and resend_ns or more have passed since the last send.
  bool ShouldResend(int64_t now_ns) const;
  uint64_t outages() const { return outages_; }  // times the deadline was missed
  int64_t last_reply_ns() const { return last_reply_ns_; }

 private:
  WatchdogParams params_;
  WatchdogState state_ = WatchdogState::kIdle;
  int64_t sent_ns_ = 0;           // last send, for the resend cadence
  int64_t waiting_since_ns_ = 0;  // first send not answered yet, for the deadline
  int64_t last_reply_ns_ = 0;
  uint64_t outages_ = 0;
};

}  // namespace anyact::embodiments::sdk
