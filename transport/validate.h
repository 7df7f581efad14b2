#pragma once
// Validation of every message type: bounds, finite floats, token range, non-zero ids. Writers run
// it before a sample leaves the process and readers after one arrives; an invalid sample is
// rejected with the reason, counted and never delivered.

#include "core/status.h"
#include "transport/messages.h"

namespace anyact::msg {

core::Status Validate(const Observation& m);
core::Status Validate(const LatentAction& m);
core::Status Validate(const EmbodimentInfo& m);
core::Status Validate(const ServerStatus& m);
core::Status Validate(const EpisodeEvent& m);
core::Status Validate(const ActionChunk& m);
core::Status Validate(const Ping& m);

}  // namespace anyact::msg
