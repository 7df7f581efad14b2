// Writers reject invalid samples before they reach the wire, and send what they were given, on
// both vendors.

#include <gtest/gtest.h>

#include "core/error.h"
#include "tests/integration/transport/samples.h"
#include "transport/transport.h"

namespace anyact::transport {
namespace {

using namespace std::chrono_literals;

class WriterTest : public ::testing::TestWithParam<Vendor> {
 protected:
  std::unique_ptr<Participant> Join() {
    ParticipantConfig c;
    c.vendor = GetParam();
    c.domain_id = testing::TestDomain(44 + static_cast<uint32_t>(GetParam()));
    return Participant::Create(c);
  }
};

TEST_P(WriterTest, OutOfBoundSequenceIsRejectedBeforeTheWireAndCounted) {
  auto p = Join();
  auto reader = p->CreateReader<msg::Observation>("test/writer", StreamQos());
  auto writer = p->CreateWriter<msg::Observation>("test/writer", StreamQos());
  ASSERT_TRUE(writer->WaitForReaders(1, 10s));
  msg::Observation bad = testing::SampleObservation(5, 0);
  bad.proprio.assign(65, 0.5f);
  const core::Status s = writer->Write(bad);
  EXPECT_EQ(s.code(), core::StatusCode::kInvalidArgument);
  EXPECT_EQ(s.message(), "test/writer: Observation: proprio has 65 elements, at most 64 allowed");
  EXPECT_EQ(writer->rejected(), 1u);
  // The writer keeps working, and only the valid sample arrives.
  ASSERT_TRUE(writer->Write(testing::SampleObservation(5, 1)).ok());
  ASSERT_TRUE(reader->Wait(10s));
  std::vector<msg::Observation> got;
  reader->Take(&got);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].step, 1u);
  EXPECT_EQ(reader->Stats().rejected, 0u);
}

TEST_P(WriterTest, AShorterStringAfterALongerOneArrivesAsWritten) {
  // A writer reuses its wire sample; each string must be the new one alone, never the new one
  // with the tail of the last (a robot's next task has a shorter instruction).
  auto p = Join();
  auto reader = p->CreateReader<msg::Observation>("test/strings", StreamQos());
  auto writer = p->CreateWriter<msg::Observation>("test/strings", StreamQos());
  ASSERT_TRUE(writer->WaitForReaders(1, 10s));
  const std::vector<std::string> texts = {std::string(300, 'l'), "short", std::string(120, 'm'),
                                          ""};
  for (size_t i = 0; i < texts.size(); ++i) {
    msg::Observation o = testing::SampleObservation(5, static_cast<uint32_t>(i));
    o.instruction = texts[i];
    ASSERT_TRUE(writer->Write(o).ok()) << "sample " << i;
  }
  std::vector<msg::Observation> got;
  for (int tries = 0; got.size() < texts.size() && tries < 100; ++tries) {
    reader->Wait(100ms);
    reader->Take(&got);
  }
  ASSERT_EQ(got.size(), texts.size());
  for (size_t i = 0; i < texts.size(); ++i) EXPECT_EQ(got[i].instruction, texts[i]) << i;
}

TEST_P(WriterTest, OneTopicNameCannotCarryTwoTypes) {
  auto p = Join();
  auto a = p->CreateWriter<msg::Ping>("test/typed", StreamQos());
  EXPECT_THROW(p->CreateWriter<msg::Observation>("test/typed", StreamQos()), core::RuntimeError);
}

INSTANTIATE_TEST_SUITE_P(Vendors, WriterTest,
                         ::testing::Values(Vendor::kFastDds, Vendor::kCycloneDds),
                         [](const auto& p) { return std::string(VendorName(p.param)); });

}  // namespace
}  // namespace anyact::transport
