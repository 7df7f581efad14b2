// A request's history is the policy's tokens for the observation k steps earlier (the pair
// (o_t-k, o_t) that labelling writes as history), never the previous step's.

#include "embodiments/sdk/token_history.h"

#include <optional>

#include <gtest/gtest.h>

#include "core/error.h"

namespace anyact::embodiments::sdk {
namespace {

msg::Tokens T(uint8_t v) { return {v, v, v, v}; }

TEST(TokenHistoryTest, EveryStepGetsTheTokensOfKStepsEarlier) {
  TokenHistory h(3);
  for (uint32_t step = 0; step < 10; ++step) {
    const std::optional<msg::Tokens> got = h.For(step);
    if (step < 3) {
      EXPECT_FALSE(got) << step;
    } else {
      ASSERT_TRUE(got) << step;
      EXPECT_EQ(*got, T(uint8_t(step - 3))) << step;  // not step - 1's
    }
    h.Add(step, T(uint8_t(step)));
  }
}

TEST(TokenHistoryTest, MissingRepliesFallBackToTheNewestOlderOne) {
  // Wall-clock runs skip steps: the newest reply at or before step - k stands in.
  TokenHistory h(2);
  h.Add(0, T(10));
  h.Add(4, T(14));
  EXPECT_EQ(*h.For(5), T(10));  // 3 is wanted; 0 is the newest at or before it
  EXPECT_EQ(*h.For(6), T(14));
  EXPECT_EQ(*h.For(9), T(14));
  h.Add(2, T(12));  // late, older than step 4: ignored
  EXPECT_EQ(*h.For(6), T(14));
  h.Add(4, T(24));  // step 4 replied again: the newer reply counts
  EXPECT_EQ(*h.For(6), T(24));
  h.Reset();
  EXPECT_FALSE(h.For(9));
}

TEST(TokenHistoryTest, KOfOneIsThePreviousStepAndKBelowOneIsRefused) {
  TokenHistory h(1);
  h.Add(0, T(1));
  EXPECT_EQ(*h.For(1), T(1));
  EXPECT_THROW(TokenHistory(0), core::ConfigError);
}

}  // namespace
}  // namespace anyact::embodiments::sdk
