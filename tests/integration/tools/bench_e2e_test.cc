// `anyact bench e2e` at its smallest: one robot per vendor setting, batching on, on seeded models.
// The table must hold a measured row per setting (replies and latencies from the clients' own
// timings) and the parts alone; bad options are refused before anything runs.

#include <filesystem>
#include <regex>

#include <gtest/gtest.h>

#include "tests/integration/transport/samples.h"
#include "tests/support/anyact_runs.h"

namespace anyact::testing {
namespace {

TEST(BenchE2eTest, OneRobotPerSettingGivesAMeasuredRowAndThePartsAlone) {
  const std::string out = ::testing::TempDir() + "bench_e2e_" + std::to_string(getpid());
  std::filesystem::remove_all(out);
  const std::string log = out + ".log";
  ASSERT_EQ(RunAnyact({"bench",     "e2e",
                       "--models",  SeededModels(3),
                       "--robots",  "1",
                       "--dds",     "cyclonedds",
                       "mixed",     "--batching",
                       "on",        "--embodiments",
                       "arm7",      "--steps",
                       "120",  // 6 s: room for cross-vendor discovery on a loaded machine
                       "--samples", "3",
                       "--threads", "1",
                       "--domain",  std::to_string(TestDomain(77)),
                       "--out",     out},
                      log),
            0)
      << ReadFile(log);
  const std::string table = ReadFile(out + "/table.md");
  EXPECT_NE(table.find("| model host forward, batch 16 (ms) |"), std::string::npos) << table;
  EXPECT_NE(table.find("| arm7 decoder forward (ms) |"), std::string::npos) << table;
  // | dds | batching | robots | replies/s | held | e2e p50 | e2e p99 | ...
  for (const char* dds : {"cyclonedds", "mixed"}) {
    std::smatch m;
    const std::regex row(std::string(R"(\| )") + dds +
                         R"( \| on \| 1 \| (\d+) \| [\d.]+% \| ([\d.]+) \| ([\d.]+) \|)");
    ASSERT_TRUE(std::regex_search(table, m, row)) << dds << "\n" << table;
    EXPECT_GT(std::stod(m[1]), 0) << "replies per second";
    EXPECT_GT(std::stod(m[2]), 0) << "p50";
    EXPECT_GE(std::stod(m[3]), std::stod(m[2])) << "p99 >= p50";
  }
  EXPECT_TRUE(std::filesystem::exists(out + "/e2e.png"));
  // The client's own timings are what the row was made of.
  EXPECT_TRUE(std::filesystem::exists(out + "/cyclonedds_b_1/arm7_0.csv"));
  std::filesystem::remove_all(out);
}

TEST(BenchE2eTest, BadOptionsAreRefusedByName) {
  const std::string log = ::testing::TempDir() + "bench_e2e_bad_" + std::to_string(getpid());
  EXPECT_NE(RunAnyact({"bench", "e2e", "--dds", "zenoh"}, log), 0);
  EXPECT_NE(ReadFile(log).find("--dds"), std::string::npos) << ReadFile(log);
  EXPECT_NE(RunAnyact({"bench", "e2e", "--domain", "225"}, log), 0);
  EXPECT_NE(ReadFile(log).find("--domain"), std::string::npos) << ReadFile(log);
}

}  // namespace
}  // namespace anyact::testing
