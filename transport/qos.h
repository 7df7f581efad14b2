#pragma once
// Named QoS profiles. Every policy is set explicitly, and both backends apply every field, because
// the two vendors' defaults differ (lease, heartbeat, resource limits) and silently break interop.

#include <chrono>
#include <cstdint>
#include <string>
#include <string_view>

#include "core/clock.h"

namespace anyact::transport {

using core::Duration;
inline constexpr Duration kInfinite = Duration::max();

enum class Reliability { kBestEffort, kReliable };
enum class HistoryKind { kKeepLast, kKeepAll };
enum class Durability { kVolatile, kTransientLocal };

struct Qos {
  std::string name;
  Reliability reliability = Reliability::kReliable;
  HistoryKind history = HistoryKind::kKeepLast;
  int32_t depth = 1;  // per instance (key), with kKeepLast
  Durability durability = Durability::kVolatile;
  int32_t max_samples = 1024;
  int32_t max_instances = 64;  // keys: one per embodiment
  int32_t max_samples_per_instance = 1024;
  Duration liveliness_lease = std::chrono::seconds(1);  // AUTOMATIC liveliness
  Duration deadline = kInfinite;                        // per instance, writer and reader alike
  Duration heartbeat = std::chrono::milliseconds(50);   // reliable writers' heartbeat period
  Duration max_blocking = std::chrono::seconds(1);      // a reliable write waits this long at most
};

// Observation and LatentAction: reliable, the newest few per embodiment, volatile.
Qos CommandQos();
// EmbodimentInfo and ServerStatus: reliable, the last one per key kept for late joiners.
Qos StatusQos();
// EpisodeEvent: reliable, every sample kept until delivered.
Qos EventQos();
// ActionChunk monitoring: best effort, newest only.
Qos SensorQos();
// Bulk ordered streams (recording, tests): reliable, keep all.
Qos StreamQos();

// Throws core::ConfigError naming the field when a profile is inconsistent.
void ValidateQos(const Qos& qos);

// "command", "status", "event", "sensor", "stream"; throws core::ConfigError otherwise.
Qos QosByName(std::string_view name);

}  // namespace anyact::transport
