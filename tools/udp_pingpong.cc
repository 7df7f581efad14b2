#include "tools/udp_pingpong.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstring>
#include <stdexcept>

#include "core/clock.h"

namespace anyact::tools {
namespace {

int BoundSocket(sockaddr_in* addr) {
  const int fd = socket(AF_INET, SOCK_DGRAM, 0);
  if (fd < 0) throw std::runtime_error("udp socket");
  const int buf = 4 << 20;
  setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &buf, sizeof(buf));
  setsockopt(fd, SOL_SOCKET, SO_SNDBUF, &buf, sizeof(buf));
  std::memset(addr, 0, sizeof(*addr));
  addr->sin_family = AF_INET;
  addr->sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t len = sizeof(*addr);
  if (bind(fd, reinterpret_cast<sockaddr*>(addr), len) != 0 ||
      getsockname(fd, reinterpret_cast<sockaddr*>(addr), &len) != 0) {
    throw std::runtime_error("udp bind on 127.0.0.1");
  }
  return fd;
}

}  // namespace

std::vector<double> UdpRoundTrips(size_t payload, int samples, int warmup) {
  if (payload > 65507) throw std::runtime_error("udp payload above 65507 bytes");
  sockaddr_in echo_addr, ping_addr;
  const int echo_fd = BoundSocket(&echo_addr);
  const int ping_fd = BoundSocket(&ping_addr);
  const pid_t child = fork();
  if (child == 0) {  // the echo side: only async-signal-safe calls after fork
    static char buf[65536];
    for (;;) {
      sockaddr_in from;
      socklen_t len = sizeof(from);
      const ssize_t n =
          recvfrom(echo_fd, buf, sizeof(buf), 0, reinterpret_cast<sockaddr*>(&from), &len);
      if (n > 0)
        sendto(echo_fd, buf, static_cast<size_t>(n), 0, reinterpret_cast<sockaddr*>(&from), len);
    }
  }
  close(echo_fd);
  std::vector<char> out(payload, 'x'), in(65536);
  timeval tv{1, 0};  // a lost datagram is retried after a second rather than hanging
  setsockopt(ping_fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof(tv));
  std::vector<double> rtts;
  for (int i = 0; i < warmup + samples; ++i) {
    const int64_t t0 = core::SteadyNs();
    sendto(ping_fd, out.data(), out.size(), 0, reinterpret_cast<sockaddr*>(&echo_addr),
           sizeof(echo_addr));
    if (recv(ping_fd, in.data(), in.size(), 0) <= 0) continue;
    if (i >= warmup) rtts.push_back(static_cast<double>(core::SteadyNs() - t0) / 1e3);
  }
  kill(child, SIGKILL);
  waitpid(child, nullptr, 0);
  close(ping_fd);
  return rtts;
}

}  // namespace anyact::tools
