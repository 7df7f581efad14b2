#pragma once
// Two hosts for tests of what crosses a network: network namespaces a and b joined by a veth pair
// (10.231.<n>.1 and .2) with multicast on. Needs root; ok() is false otherwise.

#include <unistd.h>

#include <cstdlib>
#include <string>

namespace anyact::testing {

inline bool RunQuiet(const std::string& command) {
  return std::system((command + " 2>/dev/null").c_str()) == 0;
}

// Two namespaces a and b, 10.231.<n>.1 and .2 on a veth pair with multicast on.
class TwoHosts {
 public:
  explicit TwoHosts(int n) : a_(Name("a", n)), b_(Name("b", n)) {
    // Links live in the host's namespace until moved, so their names carry the pid too (15 chars).
    const std::string id = std::to_string(getpid()) + "_" + std::to_string(n);
    const std::string va = "ava" + id, vb = "avb" + id;
    const std::string net = "10.231." + std::to_string(n) + ".";
    ok_ = RunQuiet("ip netns add " + a_) && RunQuiet("ip netns add " + b_) &&
          RunQuiet("ip link add " + va + " type veth peer name " + vb) &&
          RunQuiet("ip link set " + va + " netns " + a_) &&
          RunQuiet("ip link set " + vb + " netns " + b_) &&
          RunQuiet("ip -n " + a_ + " addr add " + net + "1/24 dev " + va) &&
          RunQuiet("ip -n " + b_ + " addr add " + net + "2/24 dev " + vb) &&
          RunQuiet("ip -n " + a_ + " link set " + va + " up multicast on") &&
          RunQuiet("ip -n " + b_ + " link set " + vb + " up multicast on") &&
          RunQuiet("ip -n " + a_ + " link set lo up") &&
          RunQuiet("ip -n " + b_ + " link set lo up") &&
          RunQuiet("ip -n " + a_ + " route add 224.0.0.0/4 dev " + va) &&
          RunQuiet("ip -n " + b_ + " route add 224.0.0.0/4 dev " + vb);
  }
  ~TwoHosts() {
    RunQuiet("ip netns del " + a_);
    RunQuiet("ip netns del " + b_);
  }
  bool ok() const { return ok_; }
  const std::string& a() const { return a_; }
  const std::string& b() const { return b_; }

 private:
  static std::string Name(const char* side, int n) {
    return std::string("anyact_") + side + std::to_string(getpid()) + "_" + std::to_string(n);
  }
  std::string a_, b_;
  bool ok_ = false;
};

}  // namespace anyact::testing
