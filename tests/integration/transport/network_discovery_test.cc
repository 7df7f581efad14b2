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
#include "transport/participant_config.h"
#include "transport/topics.h"

namespace anyact::transport {
namespace {

using namespace std::chrono_literals;

bool Run(const std::string& command) {
  return std::system((command + " 2>/dev/null").c_str()) == 0;
}

// Two namespaces a and b, 10.231.<n>.1 and .2 on a veth pair with multicast on.
class TwoHosts {
 public:
  explicit TwoHosts(int n) : a_(Name("a", n)), b_(Name("b", n)) {
    const std::string va = "anyva" + std::to_string(n), vb = "anyvb" + std::to_string(n);
    const std::string net = "10.231." + std::to_string(n) + ".";
    ok_ = Run("ip netns add " + a_) && Run("ip netns add " + b_) &&
          Run("ip link add " + va + " type veth peer name " + vb) &&
          Run("ip link set " + va + " netns " + a_) && Run("ip link set " + vb + " netns " + b_) &&
          Run("ip -n " + a_ + " addr add " + net + "1/24 dev " + va) &&
          Run("ip -n " + b_ + " addr add " + net + "2/24 dev " + vb) &&
          Run("ip -n " + a_ + " link set " + va + " up multicast on") &&
          Run("ip -n " + b_ + " link set " + vb + " up multicast on") &&
          Run("ip -n " + a_ + " link set lo up") && Run("ip -n " + b_ + " link set lo up") &&
          Run("ip -n " + a_ + " route add 224.0.0.0/4 dev " + va) &&
          Run("ip -n " + b_ + " route add 224.0.0.0/4 dev " + vb);
  }
  ~TwoHosts() {
    Run("ip netns del " + a_);
    Run("ip netns del " + b_);
  }
  bool ok() const { return ok_; }
  const std::string& a() const { return a_; }
  const std::string& b() const { return b_; }

 private:
  static std::string Name(const char* side, int n) {
    return std::string("anyact_") + side + std::to_string(getpid()) + "_" + std::to_string(n);
  }
  std::string a_, b_;
  bool ok_ = false;
};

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
