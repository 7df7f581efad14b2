#pragma once
// What the integration tests of `anyact` verbs share: a file's whole text (a process's log), and
// one seeded models folder per test process. Needs ANYACT_BIN, the anyact under test.

#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/subprocess.h"

namespace anyact::testing {

inline std::string ReadFile(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// Runs anyact with args, stdout and stderr into log; its exit code.
inline int RunAnyact(const std::vector<std::string>& args, const std::string& log) {
  std::string cmd = std::string(ANYACT_BIN);
  for (const std::string& a : args) cmd += " '" + a + "'";
  return core::Subprocess::Start({"/bin/sh", "-c", cmd + " >" + log + " 2>&1"})
      .Wait(std::chrono::seconds(600));
}

// `anyact models init --seed 3` into a folder named after `prefix` and this process (ctest runs
// each case as its own process, in parallel), made on the first call (from the test's main
// thread) and removed when the process ends.
inline std::string*& SeededModelsSlot() {
  static std::string* dir = nullptr;
  return dir;
}
inline const std::string& SeededModels(const std::string& prefix) {
  std::string*& dir = SeededModelsSlot();
  if (dir == nullptr) {
    dir = new std::string(::testing::TempDir() + prefix + "_models_" + std::to_string(getpid()));
    std::filesystem::remove_all(*dir);
    auto init = core::Subprocess::Start({"/bin/sh", "-c", "exec \"$0\" \"$@\" 2>&1", ANYACT_BIN,
                                         "models", "init", "--out", *dir, "--seed", "3"},
                                        *dir + ".out");
    EXPECT_EQ(init.Wait(std::chrono::seconds(120)), 0) << ReadFile(*dir + ".out");
    std::atexit([] { std::filesystem::remove_all(*SeededModelsSlot()); });
  }
  return *dir;
}

}  // namespace anyact::testing
