#include "embodiments/sdk/reply_matcher.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace anyact::embodiments::sdk {
namespace {

constexpr uint32_t kMe = 42;

RequestKey Key(uint64_t request_id, uint32_t step, uint64_t episode = 7, uint32_t who = kMe) {
  return RequestKey{who, episode, step, request_id};
}

TEST(ReplyMatcherTest, TheOutstandingReplyIsAcceptedOnce) {
  ReplyMatcher matcher(kMe);
  matcher.Sent(Key(1, 0));
  EXPECT_EQ(matcher.outstanding(), Key(1, 0));
  EXPECT_EQ(matcher.Match(Key(1, 0)), ReplyVerdict::kAccepted);
  EXPECT_EQ(matcher.outstanding(), std::nullopt);
  // The same reply again (a duplicate delivery) must not be executed twice.
  EXPECT_EQ(matcher.Match(Key(1, 0)), ReplyVerdict::kUnsolicited);
}

TEST(ReplyMatcherTest, DuplicateIsUnsolicitedEvenWithANewRequestOut) {
  ReplyMatcher matcher(kMe);
  matcher.Sent(Key(1, 0));
  ASSERT_EQ(matcher.Match(Key(1, 0)), ReplyVerdict::kAccepted);
  matcher.Sent(Key(2, 1));
  EXPECT_EQ(matcher.Match(Key(1, 0)), ReplyVerdict::kUnsolicited);
  EXPECT_EQ(matcher.Match(Key(2, 1)), ReplyVerdict::kAccepted);
}

TEST(ReplyMatcherTest, OlderRequestIdIsStale) {
  ReplyMatcher matcher(kMe);
  matcher.Sent(Key(1, 0));
  ASSERT_EQ(matcher.Match(Key(1, 0)), ReplyVerdict::kAccepted);
  matcher.Sent(Key(2, 4));
  // Same step and episode as the outstanding one, but the id of an answered request.
  EXPECT_EQ(matcher.Match(Key(1, 4)), ReplyVerdict::kStale);
  EXPECT_EQ(matcher.outstanding(), Key(2, 4));
}

TEST(ReplyMatcherTest, PreviousStepIsStale) {
  ReplyMatcher matcher(kMe);
  matcher.Sent(Key(5, 3));
  // The right request id echoed with another step: never execute it at step 3.
  EXPECT_EQ(matcher.Match(Key(5, 2)), ReplyVerdict::kStale);
  EXPECT_EQ(matcher.outstanding(), Key(5, 3));
  EXPECT_EQ(matcher.Match(Key(5, 3)), ReplyVerdict::kAccepted);
}

TEST(ReplyMatcherTest, AnotherEpisodeIsStale) {
  ReplyMatcher matcher(kMe);
  matcher.Sent(Key(9, 0, /*episode=*/8));
  EXPECT_EQ(matcher.Match(Key(9, 0, /*episode=*/7)), ReplyVerdict::kStale);
  EXPECT_EQ(matcher.Match(Key(9, 0, /*episode=*/8)), ReplyVerdict::kAccepted);
}

TEST(ReplyMatcherTest, AnotherEmbodimentIsForeign) {
  ReplyMatcher matcher(kMe);
  matcher.Sent(Key(1, 0));
  EXPECT_EQ(matcher.Match(Key(1, 0, 7, kMe + 1)), ReplyVerdict::kForeign);
  EXPECT_EQ(matcher.outstanding(), Key(1, 0));  // still waiting for ours
  EXPECT_EQ(matcher.Match(Key(1, 0)), ReplyVerdict::kAccepted);
  EXPECT_EQ(matcher.Match(Key(1, 0, 7, kMe + 1)), ReplyVerdict::kForeign);
}

TEST(ReplyMatcherTest, ReplacedRequestsLateReplyIsStale) {
  ReplyMatcher matcher(kMe);
  matcher.Sent(Key(1, 0));
  matcher.Sent(Key(2, 1));  // replaces request 1 (e.g. a resend while holding)
  EXPECT_EQ(matcher.Match(Key(1, 0)), ReplyVerdict::kStale);
  EXPECT_EQ(matcher.Match(Key(2, 1)), ReplyVerdict::kAccepted);
  // Still stale when it arrives after its replacement was executed.
  EXPECT_EQ(matcher.Match(Key(1, 0)), ReplyVerdict::kStale);
}

TEST(ReplyMatcherTest, CancelledRequestsReplyIsNotAccepted) {
  ReplyMatcher matcher(kMe);
  matcher.Sent(Key(3, 10));
  matcher.Cancel();
  EXPECT_EQ(matcher.outstanding(), std::nullopt);
  EXPECT_EQ(matcher.Match(Key(3, 10)), ReplyVerdict::kStale);
}

TEST(ReplyMatcherTest, NeverSentIsUnsolicited) {
  ReplyMatcher matcher(kMe);
  EXPECT_EQ(matcher.Match(Key(1, 0)), ReplyVerdict::kUnsolicited);  // nothing sent yet
  matcher.Sent(Key(4, 0));
  // An id above any sent (a previous run of this client): not ours to execute.
  EXPECT_EQ(matcher.Match(Key(5, 0)), ReplyVerdict::kUnsolicited);
  EXPECT_EQ(matcher.Match(Key(0, 0)), ReplyVerdict::kUnsolicited);
}

TEST(ReplyMatcherTest, CountsEveryVerdict) {
  ReplyMatcher matcher(kMe);
  matcher.Sent(Key(1, 0));
  matcher.Match(Key(1, 0, 7, 1));  // foreign
  matcher.Match(Key(1, 0, 7, 2));  // foreign
  matcher.Match(Key(1, 0));        // accepted
  matcher.Match(Key(1, 0));        // unsolicited (duplicate)
  matcher.Sent(Key(2, 1));
  matcher.Sent(Key(3, 2));
  matcher.Match(Key(2, 1));  // stale
  matcher.Match(Key(3, 1));  // stale (step)
  matcher.Match(Key(3, 2));  // accepted
  const MatcherCounts& c = matcher.counts();
  EXPECT_EQ(c.accepted, 2u);
  EXPECT_EQ(c.foreign, 2u);
  EXPECT_EQ(c.stale, 2u);
  EXPECT_EQ(c.unsolicited, 1u);
}

TEST(ReplyMatcherTest, NonIncreasingRequestIdsThrow) {
  ReplyMatcher matcher(kMe);
  EXPECT_THROW(matcher.Sent(Key(0, 0)), core::RuntimeError);  // 0 is never a request id
  matcher.Sent(Key(3, 0));
  EXPECT_THROW(matcher.Sent(Key(3, 1)), core::RuntimeError);
  EXPECT_THROW(matcher.Sent(Key(2, 1)), core::RuntimeError);
  EXPECT_EQ(matcher.outstanding(), Key(3, 0));  // a refused request changes nothing
  matcher.Sent(Key(4, 1));
  EXPECT_EQ(matcher.outstanding(), Key(4, 1));
}

TEST(ReplyMatcherTest, SendingForAnotherEmbodimentThrows) {
  ReplyMatcher matcher(kMe);
  EXPECT_THROW(matcher.Sent(Key(1, 0, 7, kMe + 1)), core::RuntimeError);
  EXPECT_EQ(matcher.outstanding(), std::nullopt);
}

}  // namespace
}  // namespace anyact::embodiments::sdk
