#pragma once
// What the integration tests of `anyact` verbs share: a file's whole text (a process's log), and
// a seeded models folder shared by the run's test processes. Needs ANYACT_BIN, the anyact under
// test.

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
#include "tests/support/shared_fixture.h"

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

// `anyact models init --seed S`, made once per test run and shared (shared_fixture.h); the
// tests serve it and never write into it.
inline std::string SeededModels(int seed) {
  const std::string dir =
      SharedFixture("models_seed" + std::to_string(seed), [seed](const std::string& d) {
        ASSERT_EQ(
            RunAnyact({"models", "init", "--out", d + "/models", "--seed", std::to_string(seed)},
                      d + "/init.log"),
            0)
            << ReadFile(d + "/init.log");
      });
  return dir + "/models";
}

}  // namespace anyact::testing
