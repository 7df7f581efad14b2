// `anyact echo` as a user runs it: a separate process printing what this process publishes.

#include <fstream>
#include <sstream>
#include <thread>

#include <gtest/gtest.h>

#include "core/subprocess.h"
#include "tests/integration/transport/samples.h"
#include "tests/support/anyact_runs.h"
#include "transport/transport.h"

namespace anyact::tools {
namespace {

using namespace std::chrono_literals;

class EchoTest : public ::testing::TestWithParam<transport::Vendor> {};

TEST_P(EchoTest, PrintsSamplesOfAStandardTopicAndExits) {
  const uint32_t domain = testing::TestDomain(40 + static_cast<uint32_t>(GetParam()));
  const std::string out = ::testing::TempDir() + "echo_" + std::to_string(domain) + ".txt";
  const std::string vendor(transport::VendorName(GetParam()));
  // Status topics are transient-local: echo started after the write still sees the sample.
  transport::ParticipantConfig cfg;
  cfg.vendor = GetParam();
  cfg.domain_id = domain;
  auto p = transport::Participant::Create(cfg);
  auto writer =
      p->CreateWriter<msg::EmbodimentInfo>(transport::kEmbodimentInfoTopic, transport::StatusQos());
  ASSERT_TRUE(writer->Write(testing::SampleEmbodimentInfo()).ok());
  auto echo = core::Subprocess::Start(
      {ANYACT_BIN, "echo", transport::kEmbodimentInfoTopic, "--count", "1", "--timeout", "30",
       "--dds", vendor, "--domain", std::to_string(domain)},
      out);
  ASSERT_EQ(echo.Wait(60s), 0);
  std::ifstream f(out);
  std::stringstream text;
  text << f.rdbuf();
  EXPECT_NE(text.str().find("EmbodimentInfo embodiment="), std::string::npos) << text.str();
  EXPECT_NE(text.str().find("name=planar_nav kind=1 action_dim=4 chunk=4 rate=5Hz"),
            std::string::npos)
      << text.str();
}

TEST_P(EchoTest, UnknownTopicWithoutTypeIsAClearError) {
  const std::string vendor(transport::VendorName(GetParam()));
  const std::string log = ::testing::TempDir() + "echo_unknown_" + vendor + ".txt";
  EXPECT_EQ(anyact::testing::RunAnyact({"echo", "no/such/topic", "--dds", vendor}, log), 2);
  const std::string text = anyact::testing::ReadFile(log);
  EXPECT_NE(text.find("topic=no/such/topic"), std::string::npos) << text;
  EXPECT_NE(text.find("give --type"), std::string::npos) << text;
}

INSTANTIATE_TEST_SUITE_P(Vendors, EchoTest,
                         ::testing::Values(transport::Vendor::kFastDds,
                                           transport::Vendor::kCycloneDds),
                         [](const auto& p) { return std::string(transport::VendorName(p.param)); });

}  // namespace
}  // namespace anyact::tools
