// The distributed system as a user launches it: `anyact launch` starts a policy server and three
// robots of different kinds as separate processes over DDS; the episodes run to completion and
// their EpisodeEvents reach a reader in this test process, on each vendor and mixed.

#include <signal.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>

#include <gtest/gtest.h>

#include "core/subprocess.h"
#include "tests/integration/transport/samples.h"
#include "tests/support/anyact_runs.h"
#include "tests/support/two_hosts.h"
#include "transport/transport.h"

namespace anyact::tools {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

using anyact::testing::ReadFile;

std::string Models() { return anyact::testing::SeededModels(3); }

struct Case {
  const char* name;
  const char* server_dds;
  const char* robot_dds[3];
  uint32_t domain_offset;
};

class LaunchTest : public ::testing::TestWithParam<Case> {};

TEST_P(LaunchTest, ServerAndThreeRobotsRunEpisodesToTheEnd) {
  const Case c = GetParam();
  const uint32_t domain = testing::TestDomain(c.domain_offset);
  const std::string dir = ::testing::TempDir() + "launch_" + c.name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string& models = Models();
  // Short episodes: the untrained policy never succeeds, so each runs to --max-steps.
  std::ofstream(dir + "/test.yaml")
      << "dds: cyclonedds\non_failure: stop\nprocesses:\n"
      << "  - {name: server, verb: serve, dds: " << c.server_dds << ", args: [--models, " << models
      << ", --max-batch, '4']}\n"
      << "  - {name: arm7, verb: client, dds: " << c.robot_dds[0]
      << ", args: [--embodiment, arm7, --suite, spatial, --tasks, '0', --trials, '2',"
      << " --max-steps, '25', --models, " << models << "]}\n"
      << "  - {name: arm6, verb: client, dds: " << c.robot_dds[1]
      << ", args: [--embodiment, arm6, --suite, goal, --tasks, '1', --trials, '1',"
      << " --max-steps, '20', --models, " << models << "]}\n"
      << "  - {name: nav, verb: client, dds: " << c.robot_dds[2]
      << ", args: [--embodiment, planar_nav, --nav, val_unseen, --trials, '2',"
      << " --max-steps, '30', --models, " << models << "]}\n";
  // This process reads the EpisodeEvents itself, apart from the launcher's own table.
  transport::ParticipantConfig cfg;
  cfg.vendor = transport::Vendor::kCycloneDds;
  cfg.domain_id = domain;
  auto p = transport::Participant::Create(cfg);
  std::mutex mutex;
  std::map<uint32_t, int> ends;
  std::map<uint32_t, uint32_t> steps;
  transport::ReaderOptions<msg::EpisodeEvent> ro;
  ro.on_data = [&](const msg::EpisodeEvent& e) {
    if (e.event != msg::EpisodeEventKind::kEnd) return;
    std::lock_guard lock(mutex);
    ++ends[e.embodiment_id];
    steps[e.embodiment_id] = e.steps;
  };
  auto reader = p->CreateReader<msg::EpisodeEvent>(transport::kEpisodeEventTopic,
                                                   transport::EventQos(), std::move(ro));
  auto launch =
      core::Subprocess::Start({ANYACT_BIN, "launch", dir + "/test.yaml", "--domain",
                               std::to_string(domain), "--logs", dir + "/logs", "--timeout", "240"},
                              dir + "/out.txt");
  ASSERT_EQ(launch.Wait(300s), 0) << ReadFile(dir + "/out.txt");
  std::this_thread::sleep_for(500ms);
  const std::string out = ReadFile(dir + "/out.txt");
  std::lock_guard lock(mutex);
  EXPECT_EQ(ends[msg::EmbodimentIdFromName("arm7")], 2) << out;
  EXPECT_EQ(ends[msg::EmbodimentIdFromName("arm6")], 1) << out;
  EXPECT_EQ(ends[msg::EmbodimentIdFromName("planar_nav")], 2) << out;
  // --max-steps counts LIBERO's 10 settle steps; the robot acted for the rest.
  EXPECT_EQ(steps[msg::EmbodimentIdFromName("arm7")], 15u) << out;
  EXPECT_EQ(steps[msg::EmbodimentIdFromName("arm6")], 10u) << out;
  // The launcher's table names every robot with its episode count.
  EXPECT_NE(out.find("| arm7 | spatial | 2 |"), std::string::npos) << out;
  EXPECT_NE(out.find("| arm6 | goal | 1 |"), std::string::npos) << out;
  EXPECT_NE(out.find("| planar_nav | val_unseen | 2 |"), std::string::npos) << out;
  // Every robot's replies came from the server: no step was held, none was stale.
  EXPECT_NE(ReadFile(dir + "/logs/arm7.log").find("(0 held, 0 stale replies)"), std::string::npos);
  EXPECT_NE(ReadFile(dir + "/logs/server.log").find("requests served"), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(
    Vendors, LaunchTest,
    ::testing::Values(
        Case{"cyclonedds", "cyclonedds", {"cyclonedds", "cyclonedds", "cyclonedds"}, 60},
        Case{"fastdds", "fastdds", {"fastdds", "fastdds", "fastdds"}, 61},
        Case{"mixed", "fastdds", {"cyclonedds", "fastdds", "cyclonedds"}, 62}),
    [](const auto& p) { return std::string(p.param.name); });

// The server on one host and the robots on another: discovery and traffic cross a real (veth)
// network by the vendors' multicast discovery.
TEST(LaunchNetworkTest, RobotsOnAnotherHostReachTheServer) {
  if (geteuid() != 0) GTEST_SKIP() << "needs root to create network namespaces";
  testing::TwoHosts hosts(10);
  ASSERT_TRUE(hosts.ok()) << "could not create the namespaces and veth pair";
  const std::string domain = std::to_string(testing::TestDomain(63));
  const std::string dir = ::testing::TempDir() + "launch_netns";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string& models = Models();
  std::ofstream(dir + "/robots.yaml")
      << "processes:\n"
      << "  - {name: arm7, verb: client, dds: fastdds, args: [--embodiment, arm7, --suite, "
      << "spatial, --tasks, '0', --max-steps, '20', --models, " << models << "]}\n"
      << "  - {name: nav, verb: client, args: [--embodiment, planar_nav, --nav, val_unseen, "
      << "--trials, '1', --max-steps, '20', --models, " << models << "]}\n";
  auto server =
      core::Subprocess::Start({"/usr/bin/ip", "netns", "exec", hosts.a(), ANYACT_BIN, "serve",
                               "--models", models, "--discovery", "network", "--domain", domain},
                              dir + "/server.txt");
  auto launch = core::Subprocess::Start(
      {"/usr/bin/ip", "netns", "exec", hosts.b(), ANYACT_BIN, "launch", dir + "/robots.yaml",
       "--discovery", "network", "--domain", domain, "--logs", dir + "/logs", "--timeout", "150"},
      dir + "/out.txt");
  ASSERT_EQ(launch.Wait(200s), 0) << ReadFile(dir + "/out.txt");
  server.Signal(SIGINT);
  EXPECT_EQ(server.Wait(30s), 0);
  const std::string out = ReadFile(dir + "/out.txt");
  EXPECT_NE(out.find("| arm7 | spatial | 1 |"), std::string::npos) << out;
  EXPECT_NE(out.find("| planar_nav | val_unseen | 1 |"), std::string::npos) << out;
}

TEST(LaunchFileTest, BadKeyIsAConfigErrorNamingIt) {
  const std::string file = ::testing::TempDir() + "bad_launch.yaml";
  std::ofstream(file) << "processes:\n  - {name: a, verb: serve, vendor: fastdds}\n";
  auto launch = core::Subprocess::Start(
      {"/bin/sh", "-c", std::string(ANYACT_BIN) + " launch " + file + " >" + file + ".out 2>&1"});
  EXPECT_EQ(launch.Wait(30s), 2);
  const std::string text = ReadFile(file + ".out");
  EXPECT_NE(text.find("processes[0].vendor"), std::string::npos) << text;
  EXPECT_NE(text.find("unknown key"), std::string::npos) << text;
}

}  // namespace
}  // namespace anyact::tools
