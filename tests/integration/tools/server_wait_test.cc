// A robot started before any policy server waits for one before its episode starts, instead of
// spending the episode's first seconds holding through discovery and the server's start-up.

#include <filesystem>
#include <thread>

#include <gtest/gtest.h>

#include "tests/integration/tools/live_system.h"
#include "tests/integration/transport/samples.h"

namespace anyact::tools {
namespace {

using namespace std::chrono_literals;

TEST(ServerWaitTest, ARobotStartedBeforeItsServerWaitsForItInsteadOfHolding) {
  const uint32_t domain = testing::TestDomain(79);
  const std::string dir = ::testing::TempDir() + "server_wait_test";
  std::filesystem::create_directories(dir);
  const std::string models = testing::SeededModels(3), log = dir + "/arm7.log";
  // 60 steps at 20 Hz: a robot that does not wait holds all of them before the server is up.
  core::Subprocess client = testing::StartClient(
      domain,
      {"--embodiment", "arm7", "--models", models, "--suite", "spatial", "--tasks", "0", "--trials",
       "1", "--max-steps", "60", "--clock", "wall"},
      log);
  bool waiting = false;
  for (int i = 0; i < 300 && !waiting && client.Running(); ++i) {
    std::this_thread::sleep_for(100ms);
    waiting = testing::ReadFile(log).find("waiting for a policy server") != std::string::npos;
  }
  ASSERT_TRUE(waiting) << testing::ReadFile(log);
  testing::ClientRun run;
  {
    testing::LiveServer server(domain, models, dir + "/server.log");
    run = testing::FinishClient(&client, log, 120s);
  }
  ASSERT_EQ(run.code, 0) << run.out;
  ASSERT_EQ(run.episodes.size(), 1u) << run.out;
  EXPECT_NE(run.out.find("a policy server is here"), std::string::npos) << run.out;
  // A few late first replies may hold; most steps must be the policy's.
  EXPECT_LT(run.episodes[0].held, 30) << run.out;
}

}  // namespace
}  // namespace anyact::tools
