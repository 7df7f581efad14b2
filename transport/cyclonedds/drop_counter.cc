#include "transport/cyclonedds/drop_counter.h"

#include <cstdio>
#include <mutex>
#include <vector>

#include <dds/dds.h>

#include "core/clock.h"
#include "core/log_throttle.h"

namespace anyact::transport::cyclone {
namespace {

struct Entry {
  std::string topic;
  detail::ReaderCoreBase* core;
};

struct Registry {
  std::mutex mu;
  std::vector<Entry> readers;
  bool installed = false;
  // Cyclone prints a line per sample it cannot deserialize: a peer's flood would fill the log.
  core::LogThrottle throttle{5, 10'000'000'000};
};

Registry& TheRegistry() {
  static Registry* r = new Registry;  // never destroyed: Cyclone may log during exit
  return *r;
}

void Print(std::string_view line) {
  std::fwrite(line.data(), 1, line.size(), stderr);  // what the default sink prints
  if (line.empty() || line.back() != '\n') std::fputc('\n', stderr);
}

void Sink(void*, const dds_log_data_t* d) {
  std::string_view line(d->message, d->size);
  const auto failure = ParseDeserializationFailure(line);
  if (!failure) return Print(line);
  CountDrop(*failure);  // every one is counted, printed or not
  uint64_t held = 0;
  {
    Registry& r = TheRegistry();
    std::lock_guard lock(r.mu);
    if (!r.throttle.Admit(failure->topic, core::WallNs(), &held)) return;
  }
  Print(line);
  if (held > 0)
    std::fprintf(stderr,
                 "(and %llu more samples on %s that Cyclone could not deserialize; all counted)\n",
                 static_cast<unsigned long long>(held), failure->topic.c_str());
}

}  // namespace

std::optional<DeserializationFailure> ParseDeserializationFailure(std::string_view line) {
  constexpr std::string_view kFrom = "deserialization ", kFailed = " failed (";
  if (line.find("data(application") == std::string_view::npos) return std::nullopt;
  const size_t from = line.find(kFrom);
  if (from == std::string_view::npos) return std::nullopt;
  const size_t name_at = from + kFrom.size();
  const size_t failed = line.find(kFailed, name_at);
  if (failed == std::string_view::npos) return std::nullopt;
  // TOPIC/TYPE: topic names hold slashes, type names ("anyact::wire::X") do not.
  const std::string_view names = line.substr(name_at, failed - name_at);
  const size_t slash = names.rfind('/');
  if (slash == std::string_view::npos || slash == 0) return std::nullopt;
  const size_t reason_at = failed + kFailed.size();
  const size_t close = line.find(')', reason_at);
  return DeserializationFailure{
      std::string(names.substr(0, slash)),
      std::string(line.substr(reason_at, close == std::string_view::npos ? std::string_view::npos
                                                                         : close - reason_at))};
}

void CountDropIn(std::string_view line) {
  if (const auto failure = ParseDeserializationFailure(line)) CountDrop(*failure);
}

void CountDrop(const DeserializationFailure& failure) {
  Registry& r = TheRegistry();
  std::lock_guard lock(r.mu);
  // A sample from the network is deserialized once, for all the readers of its topic.
  for (const Entry& e : r.readers) {
    if (e.topic == failure.topic)
      e.core->Reject("malformed CDR (dropped by Cyclone): " + failure.reason);
  }
}

void CountDropsFor(const std::string& topic, detail::ReaderCoreBase* core) {
  Registry& r = TheRegistry();
  std::lock_guard lock(r.mu);
  r.readers.push_back({topic, core});
  if (!r.installed) {
    dds_set_log_sink(&Sink, nullptr);
    r.installed = true;
  }
}

void StopCountingDropsFor(detail::ReaderCoreBase* core) {
  Registry& r = TheRegistry();
  std::lock_guard lock(r.mu);
  std::erase_if(r.readers, [&](const Entry& e) { return e.core == core; });
}

}  // namespace anyact::transport::cyclone
