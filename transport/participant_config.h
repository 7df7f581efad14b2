#pragma once
// How a process joins the DDS domain: vendor, domain id, discovery mode.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace anyact::transport {

enum class Vendor { kFastDds, kCycloneDds };

// kLoopback: unicast discovery on 127.0.0.1 only (works on a machine whose `lo` has no multicast,
// and keeps all traffic on the host). kNetwork: the vendors' multicast discovery on the network
// interfaces, plus any unicast peers given.
enum class Discovery { kLoopback, kNetwork };

// Both vendors map domain d to UDP ports 7400 + 250 d + ...; above 229 they overflow 65535.
inline constexpr uint32_t kMaxDomainId = 229;

struct ParticipantConfig {
  Vendor vendor = Vendor::kCycloneDds;
  uint32_t domain_id = 0;  // 0..229
  Discovery discovery = Discovery::kLoopback;
  std::string name = "anyact";
  std::string interface;           // kNetwork: interface name or address; empty for all
  std::vector<std::string> peers;  // kNetwork: extra unicast peers (addresses)
  // Fault injection for tests only: the share of outgoing packets dropped (0 in production).
  double test_loss = 0.0;
};

// "fastdds" / "cyclonedds"; throws core::ConfigError naming the value otherwise.
Vendor ParseVendor(std::string_view text);
std::string_view VendorName(Vendor vendor);
Discovery ParseDiscovery(std::string_view text);
// Throws core::ConfigError for a domain id out of range or a loss share outside [0, 1).
void Validate(const ParticipantConfig& config);

// The largest number of participants loopback discovery probes for on one host.
inline constexpr int kMaxLoopbackParticipants = 64;

}  // namespace anyact::transport
