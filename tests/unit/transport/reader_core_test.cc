// The vendor-neutral reader half, driven directly as a backend would drive it.

#include "transport/reader_core.h"

#include <gtest/gtest.h>

#include "tests/integration/transport/samples.h"

namespace anyact::transport::detail {
namespace {

using namespace std::chrono_literals;

TEST(ReaderCoreTest, InvalidSamplesAreCountedNotDelivered) {
  ReaderCore<msg::LatentAction> core("t", nullptr, 16);
  msg::LatentAction bad = testing::SampleLatentAction(msg::Precision::kFp32);
  bad.tokens[0] = 99;
  core.Deliver(std::move(bad));
  core.Reject("malformed on the wire");
  core.Deliver(testing::SampleLatentAction(msg::Precision::kFp32));
  std::vector<msg::LatentAction> out;
  EXPECT_TRUE(core.Wait(1ms));
  EXPECT_EQ(core.Take(&out, 10), 1u);
  EXPECT_TRUE(out[0] == testing::SampleLatentAction(msg::Precision::kFp32));
  EXPECT_EQ(core.Stats().rejected, 2u);
  EXPECT_EQ(core.Stats().received, 1u);
}

TEST(ReaderCoreTest, FullQueueDropsTheOldestAndCountsIt) {
  ReaderCore<msg::Ping> core("t", nullptr, 3);
  for (uint64_t i = 0; i < 5; ++i) core.Deliver(testing::SamplePing(i, 1));
  std::vector<msg::Ping> out;
  EXPECT_EQ(core.Take(&out, 100), 3u);
  EXPECT_EQ(out.front().seq, 2u);
  EXPECT_EQ(core.Stats().dropped, 2u);
  EXPECT_FALSE(core.Wait(1ms));
}

TEST(ReaderCoreTest, CallbackModeBypassesTheQueue) {
  std::vector<uint64_t> seen;
  ReaderCore<msg::Ping> core(
      "t", [&](const msg::Ping& p) { seen.push_back(p.seq); }, 3);
  core.Deliver(testing::SamplePing(7, 1));
  EXPECT_EQ(seen, std::vector<uint64_t>{7});
  std::vector<msg::Ping> out;
  EXPECT_EQ(core.Take(&out, 10), 0u);
}

TEST(ReaderCoreTest, LivelinessChangesReachTheCallback) {
  ReaderCore<msg::Ping> core("t", nullptr, 3);
  int last = -1;
  core.SetLivelinessCallback([&](int alive) { last = alive; });
  core.SetLiveliness(2);
  EXPECT_EQ(last, 2);
  EXPECT_EQ(core.Stats().alive_writers, 2);
}

}  // namespace
}  // namespace anyact::transport::detail
