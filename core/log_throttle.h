#pragma once
// Holds back a flood of one kind of log line (a hostile peer's malformed samples, each of which a
// vendor reports): the first `burst` lines of a key pass, then one per `period`, which says how
// many were held back since the last one. Takes the time as an input.

#include <cstdint>
#include <map>
#include <string>

namespace anyact::core {

class LogThrottle {
 public:
  LogThrottle(uint64_t burst, int64_t period_ns) : burst_(burst), period_ns_(period_ns) {}
  // True when this line of `key` is to be printed; then *held_back is how many of that key were
  // not printed since the last that was.
  bool Admit(const std::string& key, int64_t now_ns, uint64_t* held_back);

 private:
  struct Key {
    uint64_t seen = 0, held = 0;
    int64_t last_ns = 0;
  };
  uint64_t burst_;
  int64_t period_ns_;
  std::map<std::string, Key> keys_;
};

}  // namespace anyact::core
