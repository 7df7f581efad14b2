// A flood of one kind of log line is held back, with a count of what was held, and other kinds
// are not affected; time is an input.

#include <gtest/gtest.h>

#include "core/log_throttle.h"

namespace anyact::core {
namespace {

constexpr int64_t kSecond = 1'000'000'000;

TEST(LogThrottleTest, TheFirstLinesPassThenOnePerPeriodSayingHowManyWereHeld) {
  LogThrottle throttle(3, 10 * kSecond);
  uint64_t held = 99;
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE(throttle.Admit("obs", i, &held)) << i;
    EXPECT_EQ(held, 0u);
  }
  for (int i = 3; i < 1000; ++i) EXPECT_FALSE(throttle.Admit("obs", i, &held)) << i;
  // Ten seconds after the last printed one, the next passes and reports the 997 held back.
  EXPECT_FALSE(throttle.Admit("obs", 2 + 10 * kSecond - 1, &held));
  EXPECT_TRUE(throttle.Admit("obs", 2 + 10 * kSecond, &held));
  EXPECT_EQ(held, 998u);
  EXPECT_FALSE(throttle.Admit("obs", 3 + 10 * kSecond, &held));
  EXPECT_TRUE(throttle.Admit("obs", 3 + 20 * kSecond, &held));
  EXPECT_EQ(held, 1u);
}

TEST(LogThrottleTest, EachKeyHasItsOwnBurst) {
  LogThrottle throttle(1, kSecond);
  uint64_t held = 0;
  EXPECT_TRUE(throttle.Admit("a", 0, &held));
  EXPECT_FALSE(throttle.Admit("a", 1, &held));
  EXPECT_TRUE(throttle.Admit("b", 2, &held));
  EXPECT_EQ(held, 0u);
}

}  // namespace
}  // namespace anyact::core
