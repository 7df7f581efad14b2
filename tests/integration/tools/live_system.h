#pragma once
// A live system for integration tests: a seeded models folder, a policy server process and
// client processes on one isolated domain, and the client's per-episode table parsed back.
//
//   LiveServer server(domain, Models("record_test", 3));
//   ClientRun run = RunClient(domain, {"--embodiment", "arm7", ...}, dir + "/arm7");
//   run.code == 0;  run.episodes[0].hash;

#include <signal.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/subprocess.h"

namespace anyact::testing {

using namespace std::chrono_literals;

inline std::string ReadText(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// `anyact models init --seed S` into a temporary folder named `name`, once per process; the
// folder is the process's own, so test cases run in parallel (ctest -j) never share one.
inline std::string Models(const std::string& name, int seed) {
  const std::string dir = ::testing::TempDir() + name + "_models_" + std::to_string(::getpid());
  // Removed when the process ends.
  static struct Made {
    std::vector<std::string> dirs;
    ~Made() {
      for (const std::string& d : dirs) std::filesystem::remove_all(d);
    }
  } made;
  for (const std::string& d : made.dirs)
    if (d == dir) return dir;
  std::filesystem::remove_all(dir);
  auto init = core::Subprocess::Start(
      {ANYACT_BIN, "models", "init", "--out", dir, "--seed", std::to_string(seed)}, dir + ".out");
  EXPECT_EQ(init.Wait(120s), 0) << ReadText(dir + ".out");
  std::filesystem::remove(dir + ".out");
  made.dirs.push_back(dir);
  return dir;
}

// `anyact serve` on `domain`, stopped (SIGTERM, then killed) when this goes.
class LiveServer {
 public:
  LiveServer(uint32_t domain, const std::string& models, const std::string& out)
      : process_(core::Subprocess::Start({ANYACT_BIN, "serve", "--models", models, "--domain",
                                          std::to_string(domain), "--threads", "1"},
                                         out)) {}
  ~LiveServer() {
    process_.Signal(SIGTERM);
    process_.Wait(10s);
  }

 private:
  core::Subprocess process_;
};

// One row of the client's per-episode table.
struct EpisodeRow {
  int task = -1, trial = -1;
  std::string name, result;
  int steps = -1;
  long held = -1, stale = -1;
  std::string hash;
  // What a deterministic rerun must reproduce (not held or stale, which depend on timing).
  std::string Outcome() const {
    return std::to_string(task) + "/" + std::to_string(trial) + " " + name + " " + result + " " +
           std::to_string(steps) + " steps, state " + hash;
  }
};

struct ClientRun {
  int code = -1;
  std::string out;  // stdout and stderr
  std::vector<EpisodeRow> episodes;
};

// The rows of "| task | trial | name | result | steps | held | stale | final state hash |".
inline std::vector<EpisodeRow> ParseEpisodes(const std::string& out) {
  std::vector<EpisodeRow> rows;
  const size_t head = out.find("| task | trial | name |");
  if (head == std::string::npos) return rows;
  std::istringstream in(out.substr(head));
  std::string line;
  std::getline(in, line);  // header
  std::getline(in, line);  // |---|
  while (std::getline(in, line) && line.rfind("| ", 0) == 0) {
    std::vector<std::string> cells;
    std::istringstream cs(line.substr(1));
    std::string cell;
    while (std::getline(cs, cell, '|')) cells.push_back(cell.substr(1, cell.size() - 2));
    if (cells.size() < 8) break;
    EpisodeRow r;
    r.task = std::stoi(cells[0]), r.trial = std::stoi(cells[1]);
    r.name = cells[2], r.result = cells[3];
    r.steps = std::stoi(cells[4]), r.held = std::stol(cells[5]), r.stale = std::stol(cells[6]);
    r.hash = cells[7];
    rows.push_back(r);
  }
  return rows;
}

// `anyact client ARGS --domain D`, its stdout and stderr in `out_path`.
inline core::Subprocess StartClient(uint32_t domain, const std::vector<std::string>& args,
                                    const std::string& out_path) {
  std::string cmd = std::string("exec ") + ANYACT_BIN + " client";
  for (const std::string& a : args) cmd += " '" + a + "'";
  cmd += " --domain " + std::to_string(domain) + " 2>&1";
  return core::Subprocess::Start({"/bin/sh", "-c", cmd}, out_path);
}

inline ClientRun FinishClient(core::Subprocess* client, const std::string& out_path,
                              core::Duration timeout = 240s) {
  ClientRun run;
  run.code = client->Wait(timeout);
  run.out = ReadText(out_path);
  run.episodes = ParseEpisodes(run.out);
  return run;
}

inline ClientRun RunClient(uint32_t domain, const std::vector<std::string>& args,
                           const std::string& out_path) {
  core::Subprocess client = StartClient(domain, args, out_path);
  return FinishClient(&client, out_path);
}

}  // namespace anyact::testing
