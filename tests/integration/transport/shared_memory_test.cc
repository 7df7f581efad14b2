// Fast DDS's default shared-memory transport leaves its segments in /dev/shm when a process is
// SIGKILLed, and the next runs trip over them. anyact's participants use UDP alone; this checks
// the promise with real processes killed mid-run, on both vendors.

#include <signal.h>

#include <filesystem>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "core/subprocess.h"
#include "tests/integration/transport/samples.h"
#include "transport/transport.h"

namespace anyact::transport {
namespace {

using namespace std::chrono_literals;

// The names the vendors give their segments and semaphores (Fast DDS: fastrtps_*, iceoryx for
// Cyclone's shared memory).
std::set<std::string> VendorSegments() {
  std::set<std::string> out;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator("/dev/shm", ec)) {
    const std::string name = e.path().filename();
    for (const char* mark : {"fastrtps", "fastdds", "fast_datasharing", "iceoryx", "iox"}) {
      if (name.find(mark) != std::string::npos) out.insert(name);
    }
  }
  return out;
}

TEST(SharedMemoryTest, AKilledProcessLeavesNoSegmentsBehind) {
  ASSERT_TRUE(std::filesystem::is_directory("/dev/shm"));
  std::set<std::string> before = VendorSegments();
  uint32_t offset = 30;
  for (Vendor v : {Vendor::kFastDds, Vendor::kCycloneDds}) {
    const uint32_t domain = testing::TestDomain(offset++);
    {
      ParticipantConfig cfg;
      cfg.vendor = v;
      cfg.domain_id = domain;
      cfg.name = "shm-test";
      auto p = Participant::Create(cfg);
      auto ping = p->CreateReader<msg::Ping>("test/alive", StreamQos());
      auto peer = core::Subprocess::Start(
          {ANYACT_PEER_PATH, "alive", std::string(VendorName(v)), std::to_string(domain)});
      // A sample crossed between the processes, so the peer's transports were all in use.
      std::vector<msg::Ping> got;
      const auto end = std::chrono::steady_clock::now() + 30s;
      while (got.empty() && std::chrono::steady_clock::now() < end) {
        if (ping->Wait(50ms)) ping->Take(&got);
      }
      ASSERT_EQ(got.size(), 1u) << VendorName(v) << ": the peer's sample never arrived";
      ASSERT_TRUE(peer.Running());
      peer.Signal(SIGKILL);
      peer.Wait(10s);
    }
    for (const std::string& s : VendorSegments()) {
      if (before.insert(s).second) ADD_FAILURE() << VendorName(v) << " left /dev/shm/" << s;
    }
  }
}

}  // namespace
}  // namespace anyact::transport
