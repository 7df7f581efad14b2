#include "core/log_throttle.h"

namespace anyact::core {

bool LogThrottle::Admit(const std::string& key, int64_t now_ns, uint64_t* held_back) {
  Key& k = keys_[key];
  *held_back = 0;
  if (++k.seen <= burst_ || now_ns - k.last_ns >= period_ns_) {
    *held_back = k.held;
    k.held = 0;
    k.last_ns = now_ns;
    return true;
  }
  ++k.held;
  return false;
}

}  // namespace anyact::core
