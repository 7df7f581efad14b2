#pragma once
// Child processes for tools and integration tests: start a program with arguments, signal it,
// wait for it with a deadline. POSIX only.

#include <sys/types.h>

#include <string>
#include <vector>

#include "core/clock.h"

namespace anyact::core {

class Subprocess {
 public:
  // Starts argv[0] (a path) with argv; stderr is inherited, stdout too unless stdout_path names
  // a file to write it to. Throws RuntimeError.
  static Subprocess Start(const std::vector<std::string>& argv,
                          const std::string& stdout_path = "");
  Subprocess(Subprocess&& other) noexcept;
  Subprocess& operator=(Subprocess&& other) noexcept;
  Subprocess(const Subprocess&) = delete;
  Subprocess& operator=(const Subprocess&) = delete;
  // Kills (SIGKILL) and reaps a child still running.
  ~Subprocess();

  pid_t pid() const { return pid_; }
  bool Running();
  void Signal(int sig);
  // Waits up to timeout; returns the exit code, 128 + signal, or -1 if still running.
  int Wait(Duration timeout);

 private:
  explicit Subprocess(pid_t pid) : pid_(pid) {}
  pid_t pid_ = -1;
  int status_ = -1;
};

// The path of the running executable (for re-executing oneself in another role).
std::string SelfExecutable();

}  // namespace anyact::core
