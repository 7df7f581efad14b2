// `anyact client --record`: a real server and client record an arm episode; the dataset reader
// reads it back with the layout's fields and the policy's tokens; replaying its applied actions
// through the arm binding from the same task and trial sees the recorded frames and proprio and
// ends in the live run's final StateHash. An existing file is refused without --force and
// replaced (not appended to) with it. A wall-clock robot that holds records its holds.

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <thread>

#include <gtest/gtest.h>

#include "embodiments/sdk/episode_recorder.h"
#include "learning/datasets/hdf5_dataset.h"
#include "sim_clients/mujoco_arm/arm_environment.h"
#include "sim_clients/planar_nav/nav_environment.h"
#include "tests/integration/tools/live_system.h"
#include "tests/integration/transport/samples.h"
#include "transport/messages.h"

namespace anyact::tools {
namespace {

namespace fs = std::filesystem;
using testing::ClientRun;

constexpr int kMaxSteps = 22;  // 10 settle steps, 12 for the client: one chunk and no success

// arm7, spatial task 3, trials 0..trials-1, recorded into `file` (with `extra` arguments).
ClientRun Record(uint32_t domain, const std::string& file, int trials,
                 const std::vector<std::string>& extra = {}) {
  std::vector<std::string> args = {"--embodiment", "arm7",
                                   "--suite",      "spatial",
                                   "--tasks",      "3",
                                   "--trials",     std::to_string(trials),
                                   "--max-steps",  std::to_string(kMaxSteps),
                                   "--models",     testing::SeededModels(3),
                                   "--record",     file};
  args.insert(args.end(), extra.begin(), extra.end());
  return testing::RunClient(domain, args, file + ".out");
}

// Each case on its own domain with its own server, so cases may run in parallel.
class RecordTest : public ::testing::Test {
 protected:
  void Start(uint32_t domain_offset) {
    domain_ = testing::TestDomain(domain_offset);
    dir_ = ::testing::TempDir() + "record_test_" +
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    server_ = std::make_unique<testing::LiveServer>(domain_, testing::SeededModels(3),
                                                    dir_ + "/server.out");
  }
  uint32_t domain_ = 0;
  std::string dir_;
  std::unique_ptr<testing::LiveServer> server_;
};

TEST_F(RecordTest, ARecordedArmEpisodeReadsBackAndReplaysToTheLiveFinalState) {
  Start(90);
  const std::string file = dir_ + "/arm7.h5";
  const ClientRun run = Record(domain_, file, 2);
  ASSERT_EQ(run.code, 0) << run.out;
  ASSERT_EQ(run.episodes.size(), 2u) << run.out;

  const learning::DatasetReader reader = learning::DatasetReader::Open(file);
  ASSERT_EQ(reader.size(), 2);
  EXPECT_EQ(reader.attributes().at("embodiment"), "arm7");
  EXPECT_EQ(reader.attributes().at("suite"), "spatial");
  for (int i = 0; i < reader.size(); ++i) {
    SCOPED_TRACE("demo " + std::to_string(i));
    const learning::Demo d = reader.Read(i);
    const testing::EpisodeRow& live = run.episodes[i];
    // The layout's fields, as datagen fills them.
    EXPECT_EQ(d.embodiment, "arm7");
    EXPECT_EQ(d.embodiment_id, msg::EmbodimentIdFromName("arm7"));
    EXPECT_EQ(d.control_rate_hz, 20.0f);
    EXPECT_EQ(d.camera, "agentview");
    EXPECT_FALSE(d.instruction.empty());
    ASSERT_EQ(d.num_steps, kMaxSteps - 10);
    EXPECT_EQ(d.num_steps, live.steps);
    ASSERT_EQ(d.height, 128);
    ASSERT_EQ(d.width, 128);
    ASSERT_EQ(d.frames.size(), size_t(d.num_steps) * 128 * 128 * 3);
    ASSERT_EQ(d.proprio_dim, 8);
    ASSERT_EQ(d.action_dim, 7);
    EXPECT_EQ(d.attributes.at("suite"), "spatial");
    EXPECT_EQ(d.attributes.at("task_id"), "3");
    EXPECT_EQ(d.attributes.at("init_index"), std::to_string(i));
    EXPECT_EQ(d.attributes.at("task"), live.name);
    EXPECT_EQ(d.attributes.at("complete"), "true");
    EXPECT_EQ(d.attributes.at("clock"), "sim");
    EXPECT_EQ(d.low_dim.size(), 4u);
    EXPECT_EQ(d.attributes.at("final_state_hash"), live.hash);
    EXPECT_EQ(d.success, live.result == "success");
    // The policy's tokens: one reply per step in lock-step, each request carrying the previous
    // reply's tokens as history; no step was held.
    ASSERT_EQ(d.latent.num_tokens, 4);
    EXPECT_EQ(d.latent.num_codes, msg::kNumCodes);
    EXPECT_EQ(d.latent.model.rfind("policy seeded-3", 0), 0u) << d.latent.model;
    EXPECT_EQ(d.attributes.at("held_steps"), "");
    EXPECT_EQ(d.attributes.at("held_count"), "0");
    EXPECT_EQ(d.attributes.at("reply_steps"), "0-" + std::to_string(d.num_steps - 1));
    for (int k = 0; k < 4; ++k) EXPECT_EQ(d.latent.history[k], -1);
    for (int t = 1; t < d.num_steps; ++t)
      for (int k = 0; k < 4; ++k)
        ASSERT_EQ(d.latent.history[t * 4 + k], d.latent.tokens[(t - 1) * 4 + k]) << "step " << t;

    // Replay: the same task and trial, the recorded actions through Apply.
    const auto env = sim::arm::MakeArmEnvironment("arm7", "spatial", {.max_steps = kMaxSteps});
    env->Reset({.task = 3, .trial = i});
    const uint64_t start = env->StateHash();
    sim::EnvObservation obs;
    for (int t = 0; t < d.num_steps; ++t) {
      env->Observe(&obs);
      // The frame and proprio each action was chosen from.
      ASSERT_TRUE(std::equal(obs.rgb.begin(), obs.rgb.end(), d.frames.begin() + t * 128 * 128 * 3))
          << "frame " << t;
      ASSERT_TRUE(std::equal(obs.proprio.begin(), obs.proprio.end(), d.proprio.begin() + t * 8))
          << "proprio " << t;
      // And LIBERO's state keys beside them (ee_pos, ee_ori, gripper_states, joint_states).
      ASSERT_EQ(d.low_dim.size(), obs.low_dim.size());
      for (const auto& [key, values] : obs.low_dim) {
        const learning::LowDimSeries& series = d.low_dim.at(key);
        ASSERT_EQ(series.dim, static_cast<int>(values.size())) << key;
        ASSERT_TRUE(
            std::equal(values.begin(), values.end(), series.values.begin() + t * series.dim))
            << key << " " << t;
      }
      const std::span<const float> action(d.actions.data() + t * 7, 7);
      const sim::StepResult r = env->Apply(action);
      ASSERT_TRUE(std::equal(r.applied.begin(), r.applied.end(), action.begin()))
          << "step " << t << ": what was applied is what was recorded";
    }
    EXPECT_TRUE(env->Done());
    char hash[17];
    std::snprintf(hash, sizeof(hash), "%016llx", static_cast<unsigned long long>(env->StateHash()));
    EXPECT_EQ(hash, d.attributes.at("final_state_hash"));
    EXPECT_NE(env->StateHash(), start) << "the robot never moved: the replay proves nothing";
  }
}

TEST_F(RecordTest, AnExistingFileIsRefusedWithoutForceAndReplacedWithIt) {
  Start(94);
  const std::string file = dir_ + "/existing.h5";
  std::ofstream(file) << "not a dataset";
  const ClientRun refused = Record(domain_, file, 1);
  EXPECT_EQ(refused.code, 2) << refused.out;
  EXPECT_NE(refused.out.find("give --force to replace it"), std::string::npos) << refused.out;
  EXPECT_EQ(testing::ReadFile(file), "not a dataset");
  // --force replaces it: a readable dataset of this run's episodes only.
  const ClientRun forced = Record(domain_, file, 1, {"--force"});
  ASSERT_EQ(forced.code, 0) << forced.out;
  EXPECT_EQ(learning::DatasetReader::Open(file).size(), 1);
  // And a second --force run replaces it again rather than appending.
  ASSERT_EQ(Record(domain_, file, 1, {"--force"}).code, 0);
  EXPECT_EQ(learning::DatasetReader::Open(file).size(), 1);
  // A video-only robot has nothing to record.
  const ClientRun hand = testing::RunClient(
      domain_, {"--embodiment", "hand", "--record", dir_ + "/hand.h5"}, dir_ + "/hand.out");
  EXPECT_EQ(hand.code, 2) << hand.out;
  EXPECT_FALSE(fs::exists(dir_ + "/hand.h5"));
}

// A wall-clock robot started before any server and told not to wait for one (--server-wait 0)
// holds until one answers: its recording lists those steps, stores them as -1 (navigation applies
// nothing), and still replays exactly.
TEST(RecordHoldsTest, ARobotWaitingForItsServerRecordsItsHoldsAndReplays) {
  const uint32_t domain = testing::TestDomain(93);
  const std::string dir = ::testing::TempDir() + "record_holds_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string models = testing::SeededModels(3);
  core::Subprocess client = testing::StartClient(
      domain,
      {"--embodiment", "planar_nav", "--nav", "val_unseen", "--trials", "2", "--max-steps", "15",
       "--clock", "wall", "--server-wait", "0", "--models", models, "--record", dir + "/nav.h5"},
      dir + "/nav.out");
  std::this_thread::sleep_for(std::chrono::seconds(1));  // 5 control periods, no server
  testing::LiveServer server(domain, models, dir + "/server.out");
  const ClientRun run = testing::FinishClient(&client, dir + "/nav.out");
  ASSERT_EQ(run.code, 0) << run.out;
  ASSERT_EQ(run.episodes.size(), 2u) << run.out;
  EXPECT_GT(run.episodes[0].held, 0) << run.out;

  const learning::DatasetReader reader = learning::DatasetReader::Open(dir + "/nav.h5");
  ASSERT_EQ(reader.size(), 2);
  const auto env = sim::nav::MakeNavEnvironment(
      sim::nav::LoadOrGenerateSplit("", "val_unseen", 0.002), {.max_steps = 15});
  for (int i = 0; i < reader.size(); ++i) {
    SCOPED_TRACE("demo " + std::to_string(i));
    const learning::Demo d = reader.Read(i);
    const testing::EpisodeRow& live = run.episodes[i];
    ASSERT_EQ(d.num_steps, live.steps);
    EXPECT_EQ(d.attributes.at("held_count"), std::to_string(live.held));
    // Held steps are listed, and are the steps whose action is -1.
    std::vector<int> held;
    for (int t = 0; t < d.num_steps; ++t)
      if (d.actions[t] == -1.0f) held.push_back(t);
    EXPECT_EQ(static_cast<long>(held.size()), live.held);
    EXPECT_EQ(d.attributes.at("held_steps"), embodiments::sdk::StepRanges(held));
    env->Reset({.task = live.task});
    for (float a : d.actions) env->Apply(std::vector<float>{a});
    char hash[17];
    std::snprintf(hash, sizeof(hash), "%016llx", static_cast<unsigned long long>(env->StateHash()));
    EXPECT_EQ(hash, live.hash);
  }
}

}  // namespace
}  // namespace anyact::tools
