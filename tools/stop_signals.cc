#include "tools/stop_signals.h"

#include <csignal>

namespace anyact::tools {
namespace {

std::atomic<bool> g_stop{false};  // lock-free, so a signal handler may store to it

void OnSignal(int) { g_stop = true; }

}  // namespace

std::atomic<bool>& StopFlag() { return g_stop; }

void StopOnSignals() {
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
}

}  // namespace anyact::tools
