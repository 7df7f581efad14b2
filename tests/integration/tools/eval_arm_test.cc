// `anyact eval arm-expert`, a smoke run: one task per suite per embodiment from one evaluation
// state. The printed table parses into every embodiment x suite cell, and the expert solves each.

#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "core/subprocess.h"

namespace anyact::tools {
namespace {

using namespace std::chrono_literals;

TEST(EvalArmExpertTest, TheTableParsesAndTheExpertSolvesATaskOfEverySuiteOnEveryArm) {
  const std::string out = ::testing::TempDir() + "eval_arm_expert.txt";
  auto eval = core::Subprocess::Start({ANYACT_BIN, "eval", "arm-expert", "--embodiment", "all",
                                       "--suite", "all", "--task", "0", "--inits", "1"},
                                      out);
  ASSERT_EQ(eval.Wait(300s), 0);
  std::ifstream f(out);
  std::vector<std::string> suites;
  std::map<std::string, std::vector<std::string>> rows;
  for (std::string line; std::getline(f, line);) {
    std::stringstream words(line);
    std::string first;
    words >> first;
    if (first == "embodiment") {
      for (std::string s; words >> s;) suites.push_back(s);
    } else if (!suites.empty() && !first.empty()) {
      // "100.0% (   1)" per suite: a rate and an episode count.
      for (std::string rate, open, count; words >> rate;) {
        words >> open;
        if (open == "(") words >> open;
        rows[first].push_back(rate + " " + open);
      }
    }
  }
  ASSERT_EQ(suites, (std::vector<std::string>{"spatial", "object", "goal", "long"}));
  ASSERT_EQ(rows.size(), 4u) << "arm5, arm6, arm7, hand";
  for (const auto& [arm, cells] : rows) {
    ASSERT_EQ(cells.size(), suites.size()) << arm;
    for (size_t i = 0; i < cells.size(); ++i) {
      EXPECT_EQ(cells[i], "100.0% 1)") << arm << " on " << suites[i];
    }
  }
}

}  // namespace
}  // namespace anyact::tools
