// The client's two clocks against a real server. --clock wall: an arm and a navigation robot at
// their control rates, side by side; their episodes complete and, since replies come well within
// a control period, few steps are held; the navigation robot's recording lists those holds and
// replays to the live final state. --clock sim: the same client command run twice against one
// server, and again against a fresh one, gives the same outcomes and final StateHash.

#include <cstdio>
#include <filesystem>

#include <gtest/gtest.h>

#include "learning/datasets/hdf5_dataset.h"
#include "sim_clients/planar_nav/nav_environment.h"
#include "tests/integration/tools/live_system.h"
#include "tests/integration/transport/samples.h"

namespace anyact::tools {
namespace {

namespace fs = std::filesystem;
using testing::ClientRun;

std::string TestDir(const std::string& name) {
  const std::string dir = ::testing::TempDir() + "clock_test_" + name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::vector<std::string> Arm(const std::string& clock) {
  return {"--embodiment", "arm7",
          "--suite",      "goal",
          "--tasks",      "2",
          "--trials",     "2",
          "--max-steps",  "40",
          "--clock",      clock,
          "--models",     testing::SeededModels(1)};
}

std::vector<std::string> Nav(const std::string& clock) {
  return {"--embodiment", "planar_nav", "--nav",       "val_unseen",
          "--trials",     "3",          "--max-steps", "15",
          "--clock",      clock,        "--models",    testing::SeededModels(1)};
}

TEST(ClockTest, WallClockRobotsFinishTheirEpisodesWithFewHolds) {
  const uint32_t domain = testing::TestDomain(91);
  const std::string dir = TestDir("wall");
  testing::LiveServer server(domain, testing::SeededModels(1), dir + "/server.out");
  // A lock-step episode first: the server is up and its model warm before the clock runs.
  const std::vector<std::string> warm = {"--embodiment", "planar_nav",
                                         "--nav",        "val_unseen",
                                         "--tasks",      "0",
                                         "--max-steps",  "2",
                                         "--models",     testing::SeededModels(1)};
  ASSERT_EQ(testing::RunClient(domain, warm, dir + "/warm.out").code, 0);
  core::Subprocess arm = testing::StartClient(domain, Arm("wall"), dir + "/arm.out");
  // The navigation robot records its run: held steps must show up there, and replay.
  std::vector<std::string> nav_args = Nav("wall");
  nav_args.insert(nav_args.end(), {"--record", dir + "/nav.h5"});
  core::Subprocess nav = testing::StartClient(domain, nav_args, dir + "/nav.out");
  const ClientRun arm_run = testing::FinishClient(&arm, dir + "/arm.out");
  const ClientRun nav_run = testing::FinishClient(&nav, dir + "/nav.out");
  for (const ClientRun* run : {&arm_run, &nav_run}) {
    const char* robot = run == &arm_run ? "arm7" : "planar_nav";
    ASSERT_EQ(run->code, 0) << run->out;
    ASSERT_EQ(run->episodes.size(), run == &arm_run ? 2u : 3u) << run->out;
    long held = 0, steps = 0;
    for (const testing::EpisodeRow& e : run->episodes) {
      EXPECT_NE(e.result, "stopped") << run->out;
      EXPECT_GT(e.steps, 0) << run->out;
      held += e.held, steps += e.steps;
      std::printf("wall clock: %s task %d trial %d: %ld of %d steps held, %ld stale replies\n",
                  robot, e.task, e.trial, e.held, e.steps, e.stale);
    }
    // A wall-clock robot holds only while no reply has come in time (the first request's
    // round trip, mostly): far fewer steps than it ran.
    EXPECT_LT(held, steps) << robot << "\n" << run->out;
    ::testing::Test::RecordProperty(std::string(robot) + "_held_of_steps",
                                    std::to_string(held) + "/" + std::to_string(steps));
  }
  // The arm ran its 30 steps after the settle steps.
  EXPECT_EQ(arm_run.episodes[0].steps, 30);

  // The recording lists the held steps the client counted, stores them as -1 (no id), and
  // replays to the live final state: a navigation hold applies nothing.
  const learning::DatasetReader reader = learning::DatasetReader::Open(dir + "/nav.h5");
  ASSERT_EQ(reader.size(), 3);
  const auto env = sim::nav::MakeNavEnvironment(
      sim::nav::LoadOrGenerateSplit("", "val_unseen", 0.002), {.max_steps = 15});
  for (int i = 0; i < reader.size(); ++i) {
    const learning::Demo d = reader.Read(i);
    const testing::EpisodeRow& live = nav_run.episodes[i];
    EXPECT_EQ(d.attributes.at("clock"), "wall");
    EXPECT_EQ(d.num_steps, live.steps);
    EXPECT_EQ(d.attributes.at("held_count"), std::to_string(live.held));
    int minus_one = 0;
    for (float a : d.actions) minus_one += a == -1.0f;
    EXPECT_EQ(minus_one, live.held);
    env->Reset({.task = live.task});
    for (float a : d.actions) env->Apply(std::vector<float>{a});
    char hash[17];
    std::snprintf(hash, sizeof(hash), "%016llx", static_cast<unsigned long long>(env->StateHash()));
    EXPECT_EQ(hash, live.hash) << "episode " << i;
    EXPECT_EQ(d.attributes.at("final_state_hash"), live.hash);
  }
}

TEST(ClockTest, SimClockRunsAreDeterministic) {
  const uint32_t domain = testing::TestDomain(92);
  const std::string dir = TestDir("sim");
  std::vector<std::vector<testing::EpisodeRow>> runs[2];  // arm, nav
  const auto run_both = [&](const std::string& tag) {
    const ClientRun arm = testing::RunClient(domain, Arm("sim"), dir + "/arm_" + tag + ".out");
    const ClientRun nav = testing::RunClient(domain, Nav("sim"), dir + "/nav_" + tag + ".out");
    ASSERT_EQ(arm.code, 0) << arm.out;
    ASSERT_EQ(nav.code, 0) << nav.out;
    ASSERT_EQ(arm.episodes.size(), 2u) << arm.out;
    ASSERT_EQ(nav.episodes.size(), 3u) << nav.out;
    runs[0].push_back(arm.episodes);
    runs[1].push_back(nav.episodes);
  };
  {
    testing::LiveServer server(domain, testing::SeededModels(1), dir + "/server1.out");
    run_both("first");
    run_both("second");
  }
  // A fresh server: nothing of the earlier requests carries over.
  {
    testing::LiveServer server(domain, testing::SeededModels(1), dir + "/server2.out");
    run_both("fresh");
  }
  for (const auto& robot : runs) {
    ASSERT_EQ(robot.size(), 3u);
    for (size_t i = 0; i < robot[0].size(); ++i) {
      SCOPED_TRACE(robot[0][i].Outcome());
      EXPECT_EQ(robot[0][i].held, 0);
      EXPECT_EQ(robot[1][i].Outcome(), robot[0][i].Outcome()) << "same server, second run";
      EXPECT_EQ(robot[2][i].Outcome(), robot[0][i].Outcome()) << "fresh server";
    }
  }
  // Two initial states of one task end in different states: the hash tells episodes apart.
  EXPECT_NE(runs[0][0][0].hash, runs[0][0][1].hash);
}

}  // namespace
}  // namespace anyact::tools
