// Every shipped models folder still reaches its recorded result: models/regression.yaml lists a
// small fixed evaluation per model (greedy, fixed episodes) and the successes measured when the
// models were trained. A model that loads but has lost its skill (a wrong file, a broken
// decoder, a changed observation) fails here. Rows marked slow run only in the `slow` binary.

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <regex>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/support/anyact_runs.h"

namespace anyact::testing {
namespace {

namespace fs = std::filesystem;

constexpr char kRegression[] = ANYACT_SOURCE_DIR "/models/regression.yaml";

struct Check {
  std::string models, embodiment;
  std::vector<std::string> args;
  int episodes = 0, successes = 0, slack = 0;
  bool slow = false;
};

std::vector<Check> Checks() {
  const YAML::Node root = YAML::LoadFile(kRegression);
  std::vector<Check> checks;
  for (const YAML::Node& n : root["checks"]) {
    Check c;
    c.models = n["models"].as<std::string>();
    c.embodiment = n["embodiment"].as<std::string>();
    c.args = n["args"].as<std::vector<std::string>>();
    c.episodes = n["episodes"].as<int>();
    c.successes = n["successes"].as<int>();
    c.slack = n["slack"].as<int>(0);
    c.slow = n["slow"].as<bool>(false);
    checks.push_back(c);
  }
  return checks;
}

// "| arm7 | spatial | 10 | 40.0% (4) | ..." of eval's summary: (episodes, successes).
std::pair<int, int> Summary(const std::string& log, const std::string& embodiment) {
  const std::regex row("\\| " + embodiment + " \\| [a-z_]+ \\| (\\d+) \\| [0-9.]+% \\((\\d+)\\) \\|");
  std::smatch m;
  if (!std::regex_search(log, m, row)) return {-1, -1};
  return {std::stoi(m[1]), std::stoi(m[2])};
}

// One name per binary: CTest labels tests by name, and the two binaries carry different labels.
#if ANYACT_SLOW
#define ANYACT_SHIPPED_ROWS SlowRowsReachTheirRecordedResults
#else
#define ANYACT_SHIPPED_ROWS FastRowsReachTheirRecordedResults
#endif

TEST(ShippedModelsTest, ANYACT_SHIPPED_ROWS) {
  ASSERT_TRUE(fs::exists(kRegression)) << kRegression;
  const std::vector<Check> checks = Checks();
  int run = 0;
  for (const Check& c : checks) {
    if (c.slow != bool(ANYACT_SLOW)) continue;
    ++run;
    const std::string models = std::string(ANYACT_SOURCE_DIR) + "/models/" + c.models;
    std::vector<std::string> args = {"eval",        "offline",    "--models", models,
                                     "--embodiment", c.embodiment, "--temperature", "0",
                                     "--workers",    "2"};
    args.insert(args.end(), c.args.begin(), c.args.end());
    const std::string log = ::testing::TempDir() + "anyact_shipped_" + c.models + "_" +
                            c.embodiment + "_" + std::to_string(getpid()) + ".log";
    ASSERT_EQ(RunAnyact(args, log), 0) << ReadFile(log);
    const auto [episodes, successes] = Summary(ReadFile(log), c.embodiment);
    EXPECT_EQ(episodes, c.episodes) << c.models << " " << c.embodiment << "\n" << ReadFile(log);
    EXPECT_GE(successes, c.successes - c.slack)
        << c.models << " " << c.embodiment << " recorded " << c.successes << " of " << c.episodes
        << "\n"
        << ReadFile(log);
  }
  EXPECT_GT(run, 0) << "no check in " << kRegression;
}

}  // namespace
}  // namespace anyact::testing
