// Bad configuration names the key and the value.

#include <gtest/gtest.h>

#include "core/error.h"
#include "tests/support/message_of.h"
#include "transport/participant_config.h"
#include "transport/qos.h"

namespace anyact::transport {
namespace {

template <typename F>
std::string ErrorOf(F f) {
  return anyact::testing::MessageOf<core::ConfigError>(f);
}

TEST(ConfigTest, UnknownVendorNamesTheValue) {
  EXPECT_EQ(ParseVendor("fastdds"), Vendor::kFastDds);
  EXPECT_EQ(ParseVendor("cyclonedds"), Vendor::kCycloneDds);
  EXPECT_EQ(ErrorOf([] { ParseVendor("opendds"); }),
            "dds: vendor=opendds: expected fastdds or cyclonedds");
}

TEST(ConfigTest, DomainOutOfRangeIsRejected) {
  ParticipantConfig c;
  c.domain_id = 230;
  EXPECT_EQ(ErrorOf([&] { Validate(c); }), "dds: domain_id=230: must be in 0..229");
  c.domain_id = 229;
  c.test_loss = 1.0;
  EXPECT_EQ(ErrorOf([&] { Validate(c); }), "dds: test_loss=1: must be in [0, 1)");
}

TEST(ConfigTest, DiscoveryModes) {
  EXPECT_EQ(ParseDiscovery("loopback"), Discovery::kLoopback);
  EXPECT_EQ(ParseDiscovery("network"), Discovery::kNetwork);
  EXPECT_EQ(ErrorOf([] { ParseDiscovery("lan"); }),
            "dds: discovery=lan: expected loopback or network");
}

TEST(QosTest, EveryNamedProfileIsConsistent) {
  for (const char* name : {"command", "status", "event", "sensor", "stream"}) {
    const Qos q = QosByName(name);
    EXPECT_EQ(q.name, name);
    EXPECT_NO_THROW(ValidateQos(q)) << name;
    EXPECT_EQ(q.liveliness_lease, std::chrono::seconds(1));
    EXPECT_GE(q.heartbeat, std::chrono::milliseconds(50));
    EXPECT_LE(q.heartbeat, std::chrono::milliseconds(100));
  }
  EXPECT_EQ(StatusQos().durability, Durability::kTransientLocal);
  EXPECT_EQ(SensorQos().reliability, Reliability::kBestEffort);
  EXPECT_EQ(StreamQos().history, HistoryKind::kKeepAll);
}

TEST(QosTest, InconsistentProfilesNameTheField) {
  EXPECT_EQ(ErrorOf([] { QosByName("fast"); }),
            "qos: profile=fast: unknown profile (command, status, event, sensor, stream)");
  Qos q = CommandQos();
  q.max_samples = 10;
  EXPECT_EQ(ErrorOf([&] { ValidateQos(q); }),
            "qos command: max_samples=10: must be >= max_instances x max_samples_per_instance");
  q = CommandQos();
  q.depth = 5;
  EXPECT_EQ(ErrorOf([&] { ValidateQos(q); }),
            "qos command: depth=5: must be in 1..max_samples_per_instance");
}

}  // namespace
}  // namespace anyact::transport
