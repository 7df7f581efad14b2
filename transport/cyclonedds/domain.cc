#include "transport/cyclonedds/domain.h"

#include <cstdlib>
#include <map>
#include <mutex>

#include <dds/dds.h>
#include <fmt/format.h>

#include "core/error.h"

namespace anyact::transport::cyclone {

std::string DomainXml(const ParticipantConfig& c) {
  const int loss_permille = static_cast<int>(c.test_loss * 1000.0 + 0.5);
  std::string general, discovery;
  if (c.discovery == Discovery::kLoopback) {
    // `lo` has no multicast flag: unicast discovery to 127.0.0.1 over enough participant indices.
    general =
        "<Interfaces><NetworkInterface name=\"lo\"/></Interfaces>"
        "<AllowMulticast>false</AllowMulticast>";
    discovery = fmt::format(
        "<ParticipantIndex>auto</ParticipantIndex>"
        "<MaxAutoParticipantIndex>{}</MaxAutoParticipantIndex>"
        "<Peers><Peer address=\"127.0.0.1\"/></Peers>",
        kMaxLoopbackParticipants);
  } else {
    if (!c.interface.empty()) {
      general =
          fmt::format("<Interfaces><NetworkInterface name=\"{}\"/></Interfaces>", c.interface);
    }
    if (!c.peers.empty()) {
      discovery = "<Peers>";
      for (const auto& p : c.peers) discovery += fmt::format("<Peer address=\"{}\"/>", p);
      discovery += "</Peers>";
    }
  }
  // ANYACT_CYCLONE_TRACE=FILE writes Cyclone's full protocol trace, for debugging interop.
  std::string tracing;
  if (const char* trace = std::getenv("ANYACT_CYCLONE_TRACE")) {
    tracing = fmt::format(
        "<Tracing><Category>trace</Category><OutputFile>{}</OutputFile></Tracing>", trace);
  }
  // Large UDP datagrams cut fragmentation overhead for 64 KiB samples; heartbeat as Fast DDS's.
  return fmt::format(
      "<CycloneDDS><Domain id=\"any\"><General>{}<MaxMessageSize>65500B</MaxMessageSize>"
      "<FragmentSize>62000B</FragmentSize></General><Discovery>{}"
      "<LeaseDuration>3s</LeaseDuration></Discovery><Internal>"
      "<HeartbeatInterval>50ms</HeartbeatInterval>"
      "<SocketReceiveBufferSize min=\"default\" max=\"4MiB\"/>"
      "<Test><XmitLossiness>{}</XmitLossiness></Test></Internal>{}</Domain></CycloneDDS>",
      general, discovery, loss_permille, tracing);
}

void EnsureDomain(const ParticipantConfig& c) {
  static std::mutex mu;
  static std::map<uint32_t, dds_entity_t> domains;
  std::lock_guard lock(mu);
  if (domains.count(c.domain_id)) return;
  const dds_entity_t d = dds_create_domain(c.domain_id, DomainXml(c).c_str());
  if (d < 0 && d != DDS_RETCODE_PRECONDITION_NOT_MET) {
    throw core::RuntimeError(
        fmt::format("cyclonedds: cannot create domain {}: {}", c.domain_id, dds_strretcode(d)));
  }
  domains[c.domain_id] = d;
}

}  // namespace anyact::transport::cyclone
