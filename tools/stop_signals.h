#pragma once
// Ctrl-C (SIGINT) and SIGTERM end a long-running verb cleanly: they set a flag its loop polls.

#include <atomic>

namespace anyact::tools {

std::atomic<bool>& StopFlag();  // set once a signal arrived
void StopOnSignals();           // installs the handlers that set it

}  // namespace anyact::tools
