#include "policy_server/batcher.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/error.h"

namespace anyact::policy_server {
namespace {

constexpr int64_t Us(int64_t us) { return us * 1'000; }

msg::Observation Obs(uint32_t embodiment_id, uint32_t step = 0) {
  msg::Observation o;
  o.embodiment_id = embodiment_id;
  o.step = step;
  o.request_id = step + 1;
  return o;
}

std::vector<uint32_t> Ids(const std::vector<QueuedRequest>& batch) {
  std::vector<uint32_t> ids;
  for (const QueuedRequest& r : batch) ids.push_back(r.observation.embodiment_id);
  return ids;
}

void ExpectConfigError(const BatcherParams& params, const std::string& flag) {
  try {
    Batcher batcher(params);
    ADD_FAILURE() << "no error for " << flag;
  } catch (const core::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(flag), std::string::npos) << e.what();
  }
}

TEST(BatcherTest, BadParamsThrowNamingTheFlag) {
  ExpectConfigError({.max_batch = 0}, "--max-batch");
  ExpectConfigError({.max_batch = -3}, "--max-batch");
  ExpectConfigError({.max_batch = 257}, "--max-batch");
  ExpectConfigError({.max_batch = 8, .max_wait_ns = Us(-1)}, "--max-wait-us=-1");
  EXPECT_NO_THROW(Batcher({.max_batch = 1, .max_wait_ns = 0}));
  EXPECT_NO_THROW(Batcher({.max_batch = 256, .max_wait_ns = Us(1'000'000)}));
}

TEST(BatcherTest, OneRequestPerEmbodimentAndReplacementsAreCounted) {
  Batcher batcher({.max_batch = 8, .max_wait_ns = Us(2'000)});
  batcher.Push(Obs(1, 10), Us(0));
  batcher.Push(Obs(2, 3), Us(100));
  batcher.Push(Obs(1, 11), Us(500));  // robot 1 re-requested before its batch went out
  EXPECT_EQ(batcher.depth(), 2u);
  EXPECT_EQ(batcher.counts().queued, 3u);
  EXPECT_EQ(batcher.counts().replaced, 1u);
  auto batch = batcher.Pop(Us(2'000));
  ASSERT_EQ(batch.size(), 2u);
  // The replacement keeps robot 1's place and first arrival, but is the newer observation.
  EXPECT_EQ(batch[0].observation, Obs(1, 11));
  EXPECT_EQ(batch[0].arrived_ns, Us(500));
  EXPECT_EQ(batch[1].observation, Obs(2, 3));
}

TEST(BatcherTest, AFullBatchPopsAtOnce) {
  Batcher batcher({.max_batch = 3, .max_wait_ns = Us(1'000'000)});
  batcher.Push(Obs(1), Us(0));
  batcher.Push(Obs(2), Us(1));
  EXPECT_TRUE(batcher.Pop(Us(2)).empty());
  batcher.Push(Obs(3), Us(2));
  auto batch = batcher.Pop(Us(2));
  EXPECT_EQ(Ids(batch), (std::vector<uint32_t>{1, 2, 3}));
  EXPECT_EQ(batcher.depth(), 0u);
  EXPECT_EQ(batcher.counts().batches, 1u);
  EXPECT_EQ(batcher.counts().batched, 3u);
}

TEST(BatcherTest, AFullQueueReleasesMaxBatchOldestAndKeepsTheRest) {
  Batcher batcher({.max_batch = 2, .max_wait_ns = Us(1'000)});
  for (uint32_t id : {5u, 4u, 3u, 2u, 1u}) batcher.Push(Obs(id), Us(10 * (5 - id)));
  EXPECT_EQ(Ids(batcher.Pop(Us(40))), (std::vector<uint32_t>{5, 4}));
  EXPECT_EQ(Ids(batcher.Pop(Us(40))), (std::vector<uint32_t>{3, 2}));
  EXPECT_TRUE(batcher.Pop(Us(40)).empty());  // one left, not waited long enough
  EXPECT_EQ(Ids(batcher.Pop(Us(1'040))), (std::vector<uint32_t>{1}));
}

TEST(BatcherTest, APartialBatchWaitsForTheOldestsMaxWait) {
  Batcher batcher({.max_batch = 8, .max_wait_ns = Us(2'000)});
  EXPECT_TRUE(batcher.Pop(Us(0)).empty());
  batcher.Push(Obs(1), Us(1'000));
  batcher.Push(Obs(2), Us(2'500));
  EXPECT_TRUE(batcher.Pop(Us(2'999)).empty());
  EXPECT_EQ(batcher.counts().batches, 0u);
  // The oldest has waited 2 ms; the younger one rides along.
  EXPECT_EQ(Ids(batcher.Pop(Us(3'000))), (std::vector<uint32_t>{1, 2}));
  EXPECT_EQ(batcher.counts().batches, 1u);
  EXPECT_EQ(batcher.counts().batched, 2u);
}

TEST(BatcherTest, ZeroMaxWaitReleasesAtOnce) {
  Batcher batcher({.max_batch = 8, .max_wait_ns = 0});
  batcher.Push(Obs(1), Us(7));
  EXPECT_EQ(Ids(batcher.Pop(Us(7))), (std::vector<uint32_t>{1}));
}

TEST(BatcherTest, OldestFirstNotByEmbodimentId) {
  Batcher batcher({.max_batch = 8, .max_wait_ns = Us(100)});
  batcher.Push(Obs(30), Us(0));
  batcher.Push(Obs(10), Us(1));
  batcher.Push(Obs(20), Us(2));
  batcher.Push(Obs(5), Us(2));  // same arrival as 20: push order breaks the tie
  EXPECT_EQ(Ids(batcher.Pop(Us(100))), (std::vector<uint32_t>{30, 10, 20, 5}));
}

// A robot that re-requests faster than max_wait is still served.
TEST(BatcherTest, ReplacingDoesNotStarveARobot) {
  Batcher batcher({.max_batch = 8, .max_wait_ns = Us(2'000)});
  std::vector<QueuedRequest> batch;
  for (uint32_t step = 0; step < 10 && batch.empty(); ++step) {
    batcher.Push(Obs(1, step), Us(500 * step));
    batch = batcher.Pop(Us(500 * step));
  }
  ASSERT_EQ(batch.size(), 1u);
  EXPECT_EQ(batch[0].observation.step, 4u);  // released at 2 ms, the newest observation
}

TEST(BatcherTest, DropRemovesAGoneEmbodiment) {
  Batcher batcher({.max_batch = 8, .max_wait_ns = Us(100)});
  batcher.Push(Obs(1), Us(0));
  batcher.Push(Obs(2), Us(50));
  EXPECT_TRUE(batcher.Drop(1));
  EXPECT_FALSE(batcher.Drop(1));
  EXPECT_FALSE(batcher.Drop(99));
  EXPECT_EQ(batcher.depth(), 1u);
  EXPECT_EQ(batcher.counts().dropped, 1u);
  EXPECT_TRUE(batcher.Pop(Us(100)).empty());  // the dropped one no longer sets the clock
  EXPECT_EQ(batcher.NextDeadline(Us(100)), Us(150));
  EXPECT_EQ(Ids(batcher.Pop(Us(150))), (std::vector<uint32_t>{2}));
}

TEST(BatcherTest, NextDeadlineIsTheOldestArrivalPlusMaxWait) {
  Batcher batcher({.max_batch = 3, .max_wait_ns = Us(2'000)});
  EXPECT_EQ(batcher.NextDeadline(Us(0)), std::nullopt);
  batcher.Push(Obs(1), Us(1'000));
  EXPECT_EQ(batcher.NextDeadline(Us(1'000)), Us(3'000));
  batcher.Push(Obs(2), Us(1'500));
  batcher.Push(Obs(1, 1), Us(1'800));  // a replacement does not move the deadline
  EXPECT_EQ(batcher.NextDeadline(Us(1'800)), Us(3'000));
  batcher.Push(Obs(3), Us(2'000));
  EXPECT_EQ(batcher.NextDeadline(Us(2'000)), Us(2'000));  // full: due since the third arrived
  EXPECT_EQ(batcher.Pop(Us(2'000)).size(), 3u);
  EXPECT_EQ(batcher.NextDeadline(Us(2'000)), std::nullopt);
}

TEST(BatcherTest, HugeMaxWaitDoesNotWrap) {
  Batcher batcher({.max_batch = 8, .max_wait_ns = INT64_MAX});
  batcher.Push(Obs(1), Us(5));
  EXPECT_EQ(batcher.NextDeadline(Us(5)), INT64_MAX);
  EXPECT_TRUE(batcher.Pop(Us(1'000'000'000)).empty());
}

// With an active window, a batch does not wait for robots that are not coming: it goes as soon
// as every robot heard from within the window has a request queued.
TEST(BatcherTest, ABatchOfEveryActiveRobotGoesAtOnce) {
  Batcher batcher({.max_batch = 8, .max_wait_ns = Us(2'000), .active_window_ns = Us(100'000)});
  batcher.Push(Obs(1), Us(0));  // a lone robot: no wait at all
  EXPECT_EQ(batcher.NextDeadline(Us(0)), Us(0));
  EXPECT_EQ(Ids(batcher.Pop(Us(0))), (std::vector<uint32_t>{1}));
  batcher.Push(Obs(2), Us(10'000));  // now two robots are active; 1 is not queued
  EXPECT_EQ(batcher.NextDeadline(Us(10'000)), Us(12'000));
  EXPECT_TRUE(batcher.Pop(Us(10'500)).empty());
  batcher.Push(Obs(1, 1), Us(11'000));  // both queued: due at once, before the 2 ms wait
  EXPECT_EQ(batcher.NextDeadline(Us(11'000)), Us(11'000));
  EXPECT_EQ(Ids(batcher.Pop(Us(11'000))), (std::vector<uint32_t>{2, 1}));
  // Robot 2 falls silent: after the window it is no longer waited for.
  batcher.Push(Obs(1, 2), Us(50'000));
  EXPECT_TRUE(batcher.Pop(Us(50'000)).empty());  // 2 was heard 40 ms ago
  EXPECT_EQ(Ids(batcher.Pop(Us(52'000))), (std::vector<uint32_t>{1}));  // max_wait
  batcher.Push(Obs(1, 3), Us(115'000));  // 2 was heard 105 ms ago: outside the window
  EXPECT_EQ(Ids(batcher.Pop(Us(115'000))), (std::vector<uint32_t>{1}));
  // A robot dropped as gone is not waited for either.
  batcher.Push(Obs(3), Us(120'000));
  batcher.Pop(Us(122'000));
  batcher.Push(Obs(1, 4), Us(123'000));
  EXPECT_TRUE(batcher.Pop(Us(123'000)).empty());  // 3 heard 3 ms ago
  batcher.Drop(3);
  EXPECT_EQ(Ids(batcher.Pop(Us(123'000))), (std::vector<uint32_t>{1}));
}

TEST(BatcherTest, WithoutAWindowAPartialBatchWaits) {
  Batcher batcher({.max_batch = 8, .max_wait_ns = Us(2'000)});
  batcher.Push(Obs(1), Us(0));
  EXPECT_TRUE(batcher.Pop(Us(1'999)).empty());
  EXPECT_EQ(batcher.NextDeadline(Us(0)), Us(2'000));
}

}  // namespace
}  // namespace anyact::policy_server
