#pragma once
// Bare UDP ping-pong on 127.0.0.1: the floor any transport's round trip is compared with.

#include <cstddef>
#include <vector>

namespace anyact::tools {

// Round-trip times in microseconds of `samples` exchanges of `payload` bytes (at most 65,507)
// with an echo process forked for the purpose; `warmup` exchanges are not recorded.
std::vector<double> UdpRoundTrips(size_t payload, int samples, int warmup);

}  // namespace anyact::tools
