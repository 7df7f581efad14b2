// The benchmark through the live system equals the benchmark in one process: `anyact eval live
// --clock sim` (a server and a client per robot over DDS) gives every episode the outcome `anyact
// eval offline` (model host and decoder called directly) gives it: success, steps, the final
// simulator StateHash, and the navigation metrics.

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <unistd.h>

#include <gtest/gtest.h>

#include "core/subprocess.h"
#include "tests/integration/transport/samples.h"
#include "tests/support/anyact_runs.h"

namespace anyact::tools {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

using anyact::testing::ReadFile;

std::string Models() { return anyact::testing::SeededModels(3); }

// A row of the per-episode table: | embodiment | suite | episode | task | trial | success |
// steps | state hash | metrics |, keyed by embodiment and episode id.
struct Row {
  std::string task, trial, success, steps, hash;
  std::map<std::string, double> metrics;
};

std::vector<std::string> Cells(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream s(line.substr(1));
  for (std::string c; std::getline(s, c, '|');) {
    const size_t b = c.find_first_not_of(' '), e = c.find_last_not_of(' ');
    cells.push_back(b == std::string::npos ? "" : c.substr(b, e - b + 1));
  }
  return cells;
}

std::map<std::string, Row> EpisodeRows(const std::string& out) {
  std::map<std::string, Row> rows;
  std::stringstream s(out);
  for (std::string line; std::getline(s, line);) {
    if (line.rfind("| ", 0) != 0) continue;
    const std::vector<std::string> c = Cells(line);
    if (c.size() != 9 || c[2].size() != 16 || c[2] == "episode") continue;
    Row& r = rows[c[0] + " " + c[2]];
    r = {c[3], c[4], c[5], c[6], c[7], {}};
    std::stringstream m(c[8]);
    for (std::string item; std::getline(m, item, ',');) {
      std::stringstream kv(item);
      std::string name;
      double value;
      kv >> name >> value;
      r.metrics[name] = value;
    }
  }
  return rows;
}

// Runs `anyact ARGS`, expects exit code 0, and returns its stdout.
std::string Anyact(std::vector<std::string> args, const std::string& out_path) {
  args.insert(args.begin(), ANYACT_BIN);
  auto p = core::Subprocess::Start(args, out_path);
  EXPECT_EQ(p.Wait(240s), 0) << ReadFile(out_path);
  return ReadFile(out_path);
}

// Every episode's outcome live equals its outcome offline.
void ExpectSameOutcomes(const std::string& offline, const std::string& live, size_t episodes) {
  const std::map<std::string, Row> a = EpisodeRows(offline), b = EpisodeRows(live);
  ASSERT_EQ(a.size(), episodes) << offline;
  ASSERT_EQ(b.size(), episodes) << live;
  for (const auto& [key, x] : a) {
    const auto it = b.find(key);
    ASSERT_NE(it, b.end()) << key << " is missing live\n" << live;
    const Row& y = it->second;
    EXPECT_EQ(x.task, y.task) << key;
    EXPECT_EQ(x.trial, y.trial) << key;
    EXPECT_EQ(x.success, y.success) << key;
    EXPECT_EQ(x.steps, y.steps) << key;
    EXPECT_EQ(x.hash, y.hash) << key << ": the final simulator states differ";
    ASSERT_EQ(x.metrics.size(), y.metrics.size()) << key;
    for (const auto& [name, value] : x.metrics) {
      ASSERT_TRUE(y.metrics.count(name)) << key << " " << name;
      EXPECT_NEAR(value, y.metrics.at(name), 1e-4) << key << " " << name;
    }
  }
}

// A robot and the suite (or split) it runs: `--suite spatial` or `--nav val_unseen`.
struct Robot {
  std::string name, suite_flag, suite;
};

struct Case {
  const char* name;
  std::vector<Robot> robots;          // one `eval offline` each, one `eval live` for all
  std::vector<std::string> episodes;  // for both: which episodes, how long, which draws
  std::vector<std::string> server;    // for `eval live` only
  size_t count;                       // episodes in all
  uint32_t domain_offset;
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class EvalLiveTest : public ::testing::TestWithParam<Case> {};

TEST_P(EvalLiveTest, LiveOutcomesEqualOfflineOutcomes) {
  const Case& c = GetParam();
  const std::string dir = ::testing::TempDir() + "eval_live_" + c.name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::string offline;
  std::vector<std::string> live = {
      "eval",      "live",       "--models",  Models(),
      "--clock",   "sim",        "--domain",  std::to_string(testing::TestDomain(c.domain_offset)),
      "--run-dir", dir + "/run", "--timeout", "200"};
  std::string names;
  for (const Robot& r : c.robots) {
    std::vector<std::string> args = {"eval",         "offline", "--models",   Models(),
                                     "--embodiment", r.name,    r.suite_flag, r.suite};
    args.insert(args.end(), c.episodes.begin(), c.episodes.end());
    offline += Anyact(args, dir + "/offline_" + r.name + ".txt");
    names += (names.empty() ? "" : ",") + r.name;
    if (std::find(live.begin(), live.end(), r.suite_flag) == live.end())
      live.insert(live.end(), {r.suite_flag, r.suite});
  }
  live.insert(live.end(), {"--embodiments", names});
  live.insert(live.end(), c.episodes.begin(), c.episodes.end());
  live.insert(live.end(), c.server.begin(), c.server.end());
  const std::string out = Anyact(live, dir + "/live.txt");
  ExpectSameOutcomes(offline, out, c.count);
  // No step of the live run was held. (A stale reply, after a resend under load, is harmless in
  // lock-step: the resend carries the same ids and gets the same tokens.)
  for (const Robot& r : c.robots)
    EXPECT_NE(out.find("| " + r.name + " | 0 | "), std::string::npos) << out;
}

const Robot kArm7{"arm7", "--suite", "spatial"};
const Robot kArm6{"arm6", "--suite", "spatial"};
const Robot kNav{"planar_nav", "--nav", "val_unseen"};

// One robot alone batches nothing. Several robots on one server run with --max-batch 1: in a
// batch of several the hidden states differ in the last bits (the tokens do not), so decoded arm
// actions and with them the final MuJoCo states drift from the batch of one `eval offline` runs.
INSTANTIATE_TEST_SUITE_P(
    Suites, EvalLiveTest,
    ::testing::Values(Case{"arm7_spatial",
                           {kArm7},
                           {"--tasks", "0,1", "--trials", "2", "--seed", "11", "--max-steps", "40"},
                           {},
                           4,
                           80},
                      Case{"planar_nav_val_unseen",
                           {kNav},
                           {"--trials", "3", "--seed", "11", "--max-steps", "40"},
                           {},
                           3,
                           81},
                      Case{"three_robots_one_server",
                           {kArm7, kArm6, kNav},
                           {"--tasks", "0,1", "--trials", "1", "--seed", "5", "--max-steps", "30"},
                           {"--max-batch", "1"},
                           6,
                           82}),
    [](const auto& p) { return std::string(p.param.name); });

// Runs `anyact ARGS` with stderr into stdout; returns the exit code and sets *out.
int AnyactWithErrors(const std::string& args, std::string* out) {
  const std::string path = ::testing::TempDir() + "eval_options.txt";
  auto p = core::Subprocess::Start(
      {"/bin/sh", "-c", std::string(ANYACT_BIN) + " " + args + " 2>&1"}, path);
  const int rc = p.Wait(30s);
  *out = ReadFile(path);
  return rc;
}

TEST(EvalOptionsTest, ASuiteOrSplitNoRobotRunsIsAConfigErrorNamingIt) {
  std::string out;
  EXPECT_EQ(AnyactWithErrors("eval offline --embodiment planar_nav --suite spatial", &out), 2);
  EXPECT_NE(out.find("--suite=spatial"), std::string::npos) << out;
  EXPECT_EQ(AnyactWithErrors("eval live --embodiments arm7 --nav val_unseen", &out), 2);
  EXPECT_NE(out.find("--nav=val_unseen"), std::string::npos) << out;
  EXPECT_EQ(AnyactWithErrors("eval live --embodiments arm7", &out), 2);
  EXPECT_NE(out.find("--suite="), std::string::npos) << out;
}

}  // namespace
}  // namespace anyact::tools
