#pragma once
// Clocks: wall time stamps for messages, steady time for intervals.

#include <chrono>
#include <cstdint>

namespace anyact::core {

using Duration = std::chrono::nanoseconds;

// Nanoseconds since the Unix epoch; comparable across processes on one host.
inline int64_t WallNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

// Nanoseconds of a monotonic clock; for intervals within one process.
inline int64_t SteadyNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

}  // namespace anyact::core
