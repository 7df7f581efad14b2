#pragma once
// A bare Cyclone DDS C ping-pong (the generated Ping type, waitsets, no anyact layer): the
// reference `anyact bench transport` holds the Cyclone path of anyact's API against.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace anyact::transport {

// Echoes Ping samples from the ping topic to the pong topic until the process is killed.
void RunRawCyclonePong(uint32_t domain_id);
// Round-trip times in microseconds against a RunRawCyclonePong process on the same domain.
std::vector<double> RawCycloneRoundTrips(uint32_t domain_id, size_t payload, int samples,
                                         int warmup);

}  // namespace anyact::transport
