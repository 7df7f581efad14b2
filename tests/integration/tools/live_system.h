#pragma once
// A live system for integration tests: a policy server process and
// client processes on one isolated domain, and the client's per-episode table parsed back.
//
//   LiveServer server(domain, SeededModels(3), dir + "/server.out");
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
#include "tests/support/anyact_runs.h"

namespace anyact::testing {

using namespace std::chrono_literals;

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
  run.out = ReadFile(out_path);
  run.episodes = ParseEpisodes(run.out);
  return run;
}

inline ClientRun RunClient(uint32_t domain, const std::vector<std::string>& args,
                           const std::string& out_path) {
  core::Subprocess client = StartClient(domain, args, out_path);
  return FinishClient(&client, out_path);
}

}  // namespace anyact::testing
