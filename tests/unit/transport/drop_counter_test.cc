#include "transport/cyclonedds/drop_counter.h"

#include <gtest/gtest.h>

namespace anyact::transport::cyclone {
namespace {

// As Cyclone 0.10 logs a sample it could not deserialize (seen with a boolean byte of 2).
constexpr char kLine[] =
    "data(application, vendor 1.15): 10f78fd:96677f08:0:102 #3: deserialization "
    "anyact/v1/observation/anyact::wire::Observation failed (for reasons unknown)";

TEST(DropCounterTest, ParsesCyclonesDeserializationFailure) {
  const auto f = ParseDeserializationFailure(kLine);
  ASSERT_TRUE(f.has_value());
  EXPECT_EQ(f->topic, "anyact/v1/observation");
  EXPECT_EQ(f->reason, "for reasons unknown");
}

TEST(DropCounterTest, IgnoresOtherLines) {
  EXPECT_FALSE(ParseDeserializationFailure("").has_value());
  EXPECT_FALSE(
      ParseDeserializationFailure("ddsi_udp_conn_write to udp/127.0.0.1:7413 failed").has_value());
  // Builtin (discovery) data is not a reader's sample.
  EXPECT_FALSE(
      ParseDeserializationFailure("data(builtin, vendor 1.15): 1:2:3:4 #5: deserialization failed")
          .has_value());
}

TEST(DropCounterTest, CountsADropOnEveryReaderOfItsTopic) {
  detail::ReaderCore<msg::Ping> a("anyact/v1/ping", nullptr, 4), b("anyact/v1/ping", nullptr, 4),
      other("anyact/v1/pong", nullptr, 4);
  CountDropsFor("anyact/v1/ping", &a);
  CountDropsFor("anyact/v1/ping", &b);
  CountDropsFor("anyact/v1/pong", &other);
  CountDropIn(
      "data(application, vendor 1.15): 1:2:3:4 #5: deserialization "
      "anyact/v1/ping/anyact::wire::Ping failed (for reasons unknown)");
  EXPECT_EQ(a.Stats().rejected, 1u);
  EXPECT_EQ(b.Stats().rejected, 1u);
  EXPECT_EQ(other.Stats().rejected, 0u);
  StopCountingDropsFor(&a);
  CountDropIn(
      "data(application, vendor 1.15): 1:2:3:4 #6: deserialization "
      "anyact/v1/ping/anyact::wire::Ping failed (for reasons unknown)");
  EXPECT_EQ(a.Stats().rejected, 1u);
  EXPECT_EQ(b.Stats().rejected, 2u);
  for (auto* core : {&b, &other}) StopCountingDropsFor(core);
}

}  // namespace
}  // namespace anyact::transport::cyclone
