#pragma once
// Round trips of one payload through anyact's transport, the pong side in its own process
// (`anyact bench transport --role pong`): shared by `bench transport` and `bench e2e`.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "transport/transport.h"

namespace anyact::tools {

// A bench process's participant: the vendor, domain and discovery under test, nothing else set.
inline transport::ParticipantConfig BenchParticipant(
    transport::Vendor v, uint32_t domain,
    transport::Discovery discovery = transport::Discovery::kLoopback) {
  transport::ParticipantConfig c;
  c.vendor = v;
  c.domain_id = domain;
  c.discovery = discovery;
  c.name = "anyact-bench";
  return c;
}

// Microseconds per round trip; fewer than `samples` when some were lost.
std::vector<double> AnyactRoundTrips(
    transport::Vendor ping, transport::Vendor pong, uint32_t domain, size_t payload, int samples,
    int warmup, transport::Discovery discovery = transport::Discovery::kLoopback);

}  // namespace anyact::tools
