// The episode recorder without a runner: steps of made-up episodes in, demos of the dataset
// layout out. Tokens in effect and their history across steps without a reply, held steps
// listed and navigation holds stored as -1, one file per robot, an existing file refused unless
// forced, and steps that do not fit the spec rejected.

#include "embodiments/sdk/episode_recorder.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "core/error.h"
#include "learning/datasets/hdf5_dataset.h"
#include "transport/messages.h"

namespace anyact::embodiments::sdk {
namespace {

namespace fs = std::filesystem;

std::string TempFile(const std::string& name) {
  const std::string path = ::testing::TempDir() + "episode_recorder_" + name + ".h5";
  fs::remove(path);
  return path;
}

sim::EnvObservation Observation(const EmbodimentSpec& spec, uint8_t shade) {
  sim::EnvObservation o;
  o.width = spec.camera.width, o.height = spec.camera.height;
  o.rgb.assign(size_t(o.width) * o.height * 3, shade);
  o.proprio.assign(spec.proprio_dim, shade / 10.0f);
  o.instruction = "go somewhere";
  return o;
}

EpisodeReport Report(int task, int trial) {
  EpisodeReport r;
  r.spec = {.task = task, .trial = trial};
  r.episode_id = 1000 + task * 100 + trial;
  r.outcome.task = "task_" + std::to_string(task);
  return r;
}

using Tokens = std::array<uint8_t, kNumLatentTokens>;

TEST(EpisodeRecorderTest, StepRangesAreCompact) {
  EXPECT_EQ(StepRanges({}), "");
  EXPECT_EQ(StepRanges({4}), "4");
  EXPECT_EQ(StepRanges({0, 1, 2, 5, 7, 8}), "0-2,5,7-8");
}

TEST(EpisodeRecorderTest, NavigationEpisodeWithHoldsAndStepsWithoutReplies) {
  const EmbodimentSpec spec = LoadEmbodimentSpec("planar_nav");
  const std::string path = TempFile("nav");
  EpisodeRecorder rec = EpisodeRecorder::Create(path, spec, {.suite = "val_unseen", .model = "m"});
  EpisodeReport r = Report(2, 0);
  const Tokens a = {1, 2, 3, 4}, b = {5, 6, 7, 8};
  const std::vector<float> forward = {1}, none = {};
  // Step 0 held before any reply; 1 a reply; 2 from the same chunk; 3 held; 4 a new reply.
  const sim::EnvObservation o0 = Observation(spec, 10), o1 = Observation(spec, 20);
  rec.Step(r, {&o0, none, nullptr, true});
  rec.Step(r, {&o1, forward, &a, false});
  rec.Step(r, {&o1, forward, nullptr, false});
  rec.Step(r, {&o1, none, nullptr, true});
  rec.Step(r, {&o0, forward, &b, false});
  r.outcome.steps = 5;
  r.outcome.metrics = {{"spl", 0.25}};
  r.final_state_hash = 0xabc;
  r.complete = true;
  r.held_steps = 2;
  EXPECT_TRUE(rec.End(r));
  EXPECT_FALSE(rec.End(Report(3, 0))) << "no steps, no demo";
  rec.Close();

  const learning::DatasetReader reader = learning::DatasetReader::Open(path);
  ASSERT_EQ(reader.size(), 1);
  EXPECT_EQ(reader.attributes().at("embodiment"), "planar_nav");
  const learning::Demo d = reader.Read(0);
  EXPECT_EQ(d.embodiment, "planar_nav");
  EXPECT_EQ(d.embodiment_id, msg::EmbodimentIdFromName("planar_nav"));
  EXPECT_EQ(d.camera, "egocentric");
  EXPECT_EQ(d.control_rate_hz, 5.0f);
  EXPECT_EQ(d.instruction, "go somewhere");
  ASSERT_EQ(d.num_steps, 5);
  EXPECT_EQ(d.proprio_dim, 0);
  EXPECT_EQ(d.frames[0], 10);
  EXPECT_EQ(d.frames[size_t(128) * 128 * 3], 20);
  EXPECT_EQ(d.actions, (std::vector<float>{-1, 1, 1, -1, 1}));  // holds: -1, no id
  EXPECT_EQ(d.attributes.at("held_steps"), "0,3");
  EXPECT_EQ(d.attributes.at("held_count"), "2");
  EXPECT_EQ(d.attributes.at("reply_steps"), "1,4");
  EXPECT_EQ(d.attributes.at("final_state_hash"), "0000000000000abc");
  EXPECT_EQ(d.attributes.at("metric_spl"), "0.25");
  EXPECT_EQ(d.attributes.at("task_id"), "2");
  EXPECT_EQ(d.attributes.at("task"), "task_2");
  EXPECT_EQ(d.attributes.at("complete"), "true");
  EXPECT_EQ(d.latent.model, "policy m");
  EXPECT_EQ(d.latent.num_codes, msg::kNumCodes);
  EXPECT_EQ(d.latent.k, spec.FrameInterval());
  // Tokens in effect (0 before the first reply); history: the reply before (-1 for the first).
  EXPECT_EQ(d.latent.tokens, (std::vector<int32_t>{0, 0, 0, 0, 1, 2, 3, 4, 1, 2, 3, 4,  //
                                                   1, 2, 3, 4, 5, 6, 7, 8}));
  EXPECT_EQ(d.latent.history, (std::vector<int32_t>{-1, -1, -1, -1, -1, -1, -1, -1, -1, -1,
                                                    -1, -1, -1, -1, -1, -1, 1,  2,  3,  4}));
}

TEST(EpisodeRecorderTest, AnExistingFileIsRefusedUnlessForced) {
  const EmbodimentSpec spec = LoadEmbodimentSpec("arm7");
  const std::string path = TempFile("exists");
  std::ofstream(path) << "keep me";
  try {
    EpisodeRecorder::Create(path, spec, {});
    FAIL() << "an existing file was accepted";
  } catch (const core::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("--record=" + path + ": exists; give --force"),
              std::string::npos)
        << e.what();
  }
  std::ifstream in(path);
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), "keep me");
  EpisodeRecorder forced = EpisodeRecorder::Create(path, spec, {.force = true});
  forced.Close();
  EXPECT_EQ(learning::DatasetReader::Open(path).size(), 0);
  EXPECT_THROW(EpisodeRecorder::Create(path, LoadEmbodimentSpec("hand"), {.force = true}),
               core::ConfigError);
}

TEST(EpisodeRecorderTest, StepsThatDoNotFitTheSpecAreRejected) {
  const EmbodimentSpec spec = LoadEmbodimentSpec("arm7");
  EpisodeRecorder rec = EpisodeRecorder::Create(TempFile("bad"), spec, {});
  const sim::EnvObservation good = Observation(spec, 1);
  const std::vector<float> action(7, 0.0f), short_action(6, 0.0f), none;
  EpisodeReport r = Report(0, 0);
  rec.Step(r, {&good, action, nullptr, false});
  // An arm's hold applies its hold action: an empty one is not an arm's.
  EXPECT_THROW(rec.Step(r, {&good, none, nullptr, true}), core::RuntimeError);
  EXPECT_THROW(rec.Step(r, {&good, short_action, nullptr, false}), core::RuntimeError);
  sim::EnvObservation small = good;
  small.width = 64;
  EXPECT_THROW(rec.Step(r, {&small, action, nullptr, false}), core::RuntimeError);
  sim::EnvObservation no_proprio = good;
  no_proprio.proprio.clear();
  EXPECT_THROW(rec.Step(r, {&no_proprio, action, nullptr, false}), core::RuntimeError);
  // Another episode's step before this one ended.
  EXPECT_THROW(rec.Step(Report(1, 0), {&good, action, nullptr, false}), core::RuntimeError);
  EXPECT_TRUE(rec.End(r));
  EXPECT_EQ(rec.demos(), 1);
}

}  // namespace
}  // namespace anyact::embodiments::sdk
