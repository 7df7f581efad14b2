// Discovery in `network` mode (the vendors' multicast discovery on real interfaces), between two
// hosts made for the test: two network namespaces joined by a veth pair. The writer (the peer
// program) runs in one, `anyact echo` in the other; all four vendor pairs.

#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "core/subprocess.h"
#include "tests/integration/transport/samples.h"
#include "tests/support/two_hosts.h"
#include "transport/participant_config.h"
#include "transport/topics.h"

namespace anyact::transport {
namespace {

using namespace std::chrono_literals;
using testing::TwoHosts;

struct Pair {
  Vendor writer, reader;
  int index;
};

class NetworkDiscoveryTest : public ::testing::TestWithParam<Pair> {};

TEST_P(NetworkDiscoveryTest, StatusReachesAnotherHostByMulticastDiscovery) {
  if (geteuid() != 0) GTEST_SKIP() << "needs root to create network namespaces";
  TwoHosts hosts(GetParam().index);
  ASSERT_TRUE(hosts.ok()) << "could not create the namespaces and veth pair";
  const std::string domain = std::to_string(testing::TestDomain(50 + GetParam().index));
  auto writer = core::Subprocess::Start(
      {"/usr/bin/ip", "netns", "exec", hosts.a(), ANYACT_PEER_PATH, "announce",
       std::string(VendorName(GetParam().writer)), domain, "0", "network"});
  const std::string out = ::testing::TempDir() + "netdisc_" + domain + ".txt";
  auto echo = core::Subprocess::Start(
      {"/usr/bin/ip", "netns", "exec", hosts.b(), ANYACT_BIN, "echo", kEmbodimentInfoTopic,
       "--count", "1", "--timeout", "60", "--discovery", "network", "--dds",
       std::string(VendorName(GetParam().reader)), "--domain", domain},
      out);
  ASSERT_EQ(echo.Wait(90s), 0);
  std::ifstream f(out);
  std::stringstream text;
  text << f.rdbuf();
  EXPECT_NE(text.str().find("name=planar_nav"), std::string::npos) << text.str();
}

INSTANTIATE_TEST_SUITE_P(Pairs, NetworkDiscoveryTest,
                         ::testing::Values(Pair{Vendor::kFastDds, Vendor::kFastDds, 0},
                                           Pair{Vendor::kCycloneDds, Vendor::kCycloneDds, 1},
                                           Pair{Vendor::kFastDds, Vendor::kCycloneDds, 2},
                                           Pair{Vendor::kCycloneDds, Vendor::kFastDds, 3}),
                         [](const auto& p) {
                           return std::string(VendorName(p.param.writer)) + "To" +
                                  std::string(VendorName(p.param.reader));
                         });

}  // namespace
}  // namespace anyact::transport
