#pragma once
// Cyclone drops a sample it cannot deserialize (a bad boolean, a string longer than its bound)
// before any reader sees it, and says so only in its log: "deserialization TOPIC/TYPE failed
// (REASON)". A process-wide log sink counts each such line as a reject on every reader of that
// topic in the process, and passes every line on to stderr as Cyclone would. (The line's domain
// id is not the participant's: Cyclone logs 0 for a domain made from our XML, so a process with
// readers of one topic on two domains counts a drop on both.)

#include <optional>
#include <string>
#include <string_view>

#include "transport/reader_core.h"

namespace anyact::transport::cyclone {

struct DeserializationFailure {
  std::string topic;
  std::string reason;
};

// The topic and reason of a Cyclone log line about a dropped application sample, if it is one.
std::optional<DeserializationFailure> ParseDeserializationFailure(std::string_view line);

// Readers register for the lifetime of their dds reader; the sink is installed on the first.
void CountDropsFor(const std::string& topic, detail::ReaderCoreBase* core);
void StopCountingDropsFor(detail::ReaderCoreBase* core);
// What the sink does with each log line.
void CountDropIn(std::string_view line);
// The same for a line already parsed.
void CountDrop(const DeserializationFailure& failure);

}  // namespace anyact::transport::cyclone
