#pragma once
// One-line human-readable summaries of messages, for `anyact echo` and logs.

#include <string>

#include "transport/messages.h"

namespace anyact::msg {

#define ANYACT_DECLARE_DESCRIBE(T) std::string Describe(const T& m);
ANYACT_WIRE_TYPES(ANYACT_DECLARE_DESCRIBE)
#undef ANYACT_DECLARE_DESCRIBE

}  // namespace anyact::msg
