#include "embodiments/sdk/deadline_watchdog.h"

#include <gtest/gtest.h>

namespace anyact::embodiments::sdk {
namespace {

constexpr int64_t Ms(int64_t ms) { return ms * 1'000'000; }

// Deadline 500 ms, resend every 1 s (the defaults, spelled out so the times below read plainly).
DeadlineWatchdog Make() {
  return DeadlineWatchdog({.deadline_ns = Ms(500), .resend_ns = Ms(1000)});
}

TEST(DeadlineWatchdogTest, IdleWithoutARequest) {
  DeadlineWatchdog dog = Make();
  EXPECT_EQ(dog.Poll(Ms(10'000)), WatchdogState::kIdle);
  EXPECT_FALSE(dog.ShouldResend(Ms(10'000)));
  EXPECT_EQ(dog.outages(), 0u);
}

TEST(DeadlineWatchdogTest, NoHoldBeforeTheDeadline) {
  DeadlineWatchdog dog = Make();
  dog.RequestSent(Ms(100));
  EXPECT_EQ(dog.Poll(Ms(100)), WatchdogState::kWaiting);
  EXPECT_EQ(dog.Poll(Ms(599)), WatchdogState::kWaiting);
  EXPECT_EQ(dog.Poll(Ms(600)), WatchdogState::kWaiting);  // exactly the deadline: in time
  EXPECT_EQ(dog.outages(), 0u);
  EXPECT_FALSE(dog.ShouldResend(Ms(600)));
}

TEST(DeadlineWatchdogTest, HoldsAfterTheDeadline) {
  DeadlineWatchdog dog = Make();
  dog.RequestSent(Ms(100));
  EXPECT_EQ(dog.Poll(Ms(600) + 1), WatchdogState::kHolding);
  EXPECT_EQ(dog.outages(), 1u);
}

TEST(DeadlineWatchdogTest, AReplyInTimeNeverHolds) {
  DeadlineWatchdog dog = Make();
  for (int64_t t = 0; t < 10'000; t += 100) {
    dog.RequestSent(Ms(t));
    EXPECT_EQ(dog.Poll(Ms(t + 50)), WatchdogState::kWaiting);
    dog.ReplyAccepted(Ms(t + 90));  // 90 ms round trips
    EXPECT_EQ(dog.Poll(Ms(t + 95)), WatchdogState::kIdle);
  }
  EXPECT_EQ(dog.outages(), 0u);
  EXPECT_EQ(dog.last_reply_ns(), Ms(9'990));
}

// A runner that re-requests every 300 ms must still hold when nothing answers at all.
TEST(DeadlineWatchdogTest, DeadlineRunsFromTheFirstUnansweredRequest) {
  DeadlineWatchdog dog = Make();
  dog.RequestSent(Ms(0));
  dog.RequestSent(Ms(300));
  EXPECT_EQ(dog.Poll(Ms(450)), WatchdogState::kWaiting);
  dog.RequestSent(Ms(500));
  EXPECT_EQ(dog.Poll(Ms(501)), WatchdogState::kHolding);
}

TEST(DeadlineWatchdogTest, OneOutageIsCountedOnce) {
  DeadlineWatchdog dog = Make();
  dog.RequestSent(Ms(0));
  for (int64_t t = 600; t < 5'000; t += 100) {
    EXPECT_EQ(dog.Poll(Ms(t)), WatchdogState::kHolding);
    if (dog.ShouldResend(Ms(t))) dog.RequestSent(Ms(t));
  }
  EXPECT_EQ(dog.outages(), 1u);
  dog.ReplyAccepted(Ms(5'000));
  dog.RequestSent(Ms(5'100));
  EXPECT_EQ(dog.Poll(Ms(5'500)), WatchdogState::kWaiting);
  EXPECT_EQ(dog.Poll(Ms(5'700)), WatchdogState::kHolding);  // a second outage
  EXPECT_EQ(dog.Poll(Ms(5'800)), WatchdogState::kHolding);
  EXPECT_EQ(dog.outages(), 2u);
}

TEST(DeadlineWatchdogTest, ResendsEveryResendPeriodWhileHolding) {
  DeadlineWatchdog dog = Make();
  dog.RequestSent(Ms(0));
  EXPECT_FALSE(dog.ShouldResend(Ms(450)));  // waiting, not holding: no resend yet
  ASSERT_EQ(dog.Poll(Ms(600)), WatchdogState::kHolding);
  EXPECT_FALSE(dog.ShouldResend(Ms(600)));  // the last send is 600 ms old
  EXPECT_FALSE(dog.ShouldResend(Ms(999)));
  EXPECT_TRUE(dog.ShouldResend(Ms(1'000)));
  dog.RequestSent(Ms(1'000));
  EXPECT_FALSE(dog.ShouldResend(Ms(1'500)));
  EXPECT_TRUE(dog.ShouldResend(Ms(2'000)));
  // Polling at 10 ms for 5 s resends at 1, 2, 3, 4, 5 s: once per period, not once per poll.
  DeadlineWatchdog paced = Make();
  paced.RequestSent(Ms(0));
  int resends = 0;
  for (int64_t t = 10; t <= 5'000; t += 10) {
    paced.Poll(Ms(t));
    if (paced.ShouldResend(Ms(t))) {
      paced.RequestSent(Ms(t));
      ++resends;
    }
  }
  EXPECT_EQ(resends, 5);
}

TEST(DeadlineWatchdogTest, ResumesOnAReply) {
  DeadlineWatchdog dog = Make();
  dog.RequestSent(Ms(0));
  ASSERT_EQ(dog.Poll(Ms(700)), WatchdogState::kHolding);
  dog.ReplyAccepted(Ms(2'500));
  EXPECT_EQ(dog.last_reply_ns(), Ms(2'500));
  EXPECT_EQ(dog.Poll(Ms(2'500)), WatchdogState::kIdle);
  EXPECT_FALSE(dog.ShouldResend(Ms(9'000)));
  // The next request waits afresh: its deadline runs from its own send.
  dog.RequestSent(Ms(2'600));
  EXPECT_EQ(dog.Poll(Ms(3'000)), WatchdogState::kWaiting);
  EXPECT_EQ(dog.outages(), 1u);
}

}  // namespace
}  // namespace anyact::embodiments::sdk
