#include "transport/qos.h"

#include "core/error.h"

namespace anyact::transport {

using namespace std::chrono_literals;

Qos CommandQos() {
  Qos q;
  q.name = "command";
  q.history = HistoryKind::kKeepLast;
  q.depth = 4;
  q.max_instances = 256;
  q.max_samples_per_instance = 4;
  q.max_samples = 256 * 4;
  return q;
}

Qos StatusQos() {
  Qos q;
  q.name = "status";
  q.durability = Durability::kTransientLocal;
  q.depth = 1;
  q.max_instances = 256;
  q.max_samples_per_instance = 1;
  q.max_samples = 256;
  return q;
}

Qos EventQos() {
  Qos q;
  q.name = "event";
  q.history = HistoryKind::kKeepAll;
  // Transient-local for the same reason as StreamQos: no episode result may be lost.
  q.durability = Durability::kTransientLocal;
  q.max_instances = 256;
  q.max_samples_per_instance = 64;
  q.max_samples = 256 * 64;
  return q;
}

Qos SensorQos() {
  Qos q;
  q.name = "sensor";
  q.reliability = Reliability::kBestEffort;
  q.depth = 1;
  q.max_instances = 256;
  q.max_samples_per_instance = 1;
  q.max_samples = 256;
  return q;
}

Qos StreamQos() {
  Qos q;
  q.name = "stream";
  q.history = HistoryKind::kKeepAll;
  // A Cyclone DDS volatile reader drops what a foreign writer sent before the first heartbeat
  // it processes; a transient-local one asks for it (see docs/dds-interop.md).
  q.durability = Durability::kTransientLocal;
  q.max_instances = 64;
  q.max_samples_per_instance = 256;
  q.max_samples = 64 * 256;
  q.max_blocking = 5s;
  return q;
}

void ValidateQos(const Qos& q) {
  auto bad = [&](const char* key, auto value, const char* why) {
    throw core::ConfigError("qos " + q.name, key, std::to_string(value), why);
  };
  if (q.max_instances <= 0) bad("max_instances", q.max_instances, "must be > 0");
  if (q.max_samples_per_instance <= 0) {
    bad("max_samples_per_instance", q.max_samples_per_instance, "must be > 0");
  }
  // Fast DDS refuses fewer; Cyclone would silently refuse samples of the extra keys.
  if (q.max_samples < q.max_instances * q.max_samples_per_instance) {
    bad("max_samples", q.max_samples, "must be >= max_instances x max_samples_per_instance");
  }
  if (q.history == HistoryKind::kKeepLast &&
      (q.depth <= 0 || q.depth > q.max_samples_per_instance)) {
    bad("depth", q.depth, "must be in 1..max_samples_per_instance");
  }
  if (q.liveliness_lease <= Duration::zero())
    bad("liveliness_lease", q.liveliness_lease.count(), "must be > 0");
  if (q.heartbeat <= Duration::zero()) bad("heartbeat", q.heartbeat.count(), "must be > 0");
}

Qos QosByName(std::string_view name) {
  if (name == "command") return CommandQos();
  if (name == "status") return StatusQos();
  if (name == "event") return EventQos();
  if (name == "sensor") return SensorQos();
  if (name == "stream") return StreamQos();
  throw core::ConfigError("qos", "profile", std::string(name),
                          "unknown profile (command, status, event, sensor, stream)");
}

}  // namespace anyact::transport
