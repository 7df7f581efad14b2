// `anyact datagen nav-episodes` then `anyact datagen nav`, as a user runs them, and the dataset
// read back: the frames and actions of each demo are its episode's expert rollout, and walkers
// (--distractors) change the frames but not the actions.

#include <algorithm>
#include <filesystem>

#include <gtest/gtest.h>

#include "core/subprocess.h"
#include "learning/datasets/hdf5_dataset.h"
#include "sim_clients/planar_nav/episode_io.h"
#include "tests/support/demo_mark.h"

namespace anyact::tools {
namespace {

using namespace std::chrono_literals;

TEST(DatagenNavTest, WritesExpertRolloutsAsDemosAndResumes) {
  const std::string dir = ::testing::TempDir() + "anyact_datagen_nav";
  std::filesystem::remove_all(dir);
  auto episodes = core::Subprocess::Start(
      {ANYACT_BIN, "datagen", "nav-episodes", "--out", dir + "/r2r", "--scale", "0.004"},
      dir + ".episodes.txt");
  ASSERT_EQ(episodes.Wait(120s), 0);
  const std::string file = dir + "/val_unseen.h5";
  for (const char* limit : {"2", "4"}) {  // the second run resumes after the first two demos
    auto datagen = core::Subprocess::Start(
        {ANYACT_BIN, "datagen", "nav", "--episodes", dir + "/r2r", "--split", "val_unseen",
         "--limit", limit, "--size", "32", "--out", file},
        dir + ".datagen.txt");
    ASSERT_EQ(datagen.Wait(120s), 0);
    if (std::string(limit) == "2") {
      testing::MarkDemo(file, 0, "kept 0");
      testing::MarkDemo(file, 1, "kept 1");
    }
  }
  const sim::nav::Split split = sim::nav::ReadSplit(dir + "/r2r", "val_unseen");
  const learning::DatasetReader reader = learning::DatasetReader::Open(file);
  ASSERT_EQ(reader.size(), 4);
  for (int i = 0; i < 4; ++i) {
    const learning::Demo d = reader.Read(i);
    // A resume keeps the first run's demos (their marks survive) and appends the rest.
    const auto mark = d.attributes.find(testing::kDemoMark);
    EXPECT_EQ(mark == d.attributes.end() ? "" : mark->second,
              i < 2 ? "kept " + std::to_string(i) : "")
        << "demo " << i;
    const sim::nav::Episode& e = split.episodes[i];
    const sim::nav::GroundTruth& gt = split.ground_truth.at(e.episode_id);
    EXPECT_EQ(d.instruction, e.instruction);
    EXPECT_EQ(d.embodiment, "planar_nav");
    EXPECT_EQ(d.num_steps, static_cast<int>(gt.actions.size()));
    EXPECT_EQ(d.frames.size(), gt.actions.size() * 32 * 32 * 3);
    ASSERT_EQ(d.actions.size(), gt.actions.size());
    for (size_t t = 0; t < gt.actions.size(); ++t) {
      EXPECT_EQ(d.actions[t], static_cast<float>(gt.actions[t]));
    }
    EXPECT_TRUE(d.success);
    EXPECT_EQ(d.attributes.at("episode_id"), std::to_string(e.episode_id));
    EXPECT_EQ(d.attributes.at("distractors"), "0");
  }
  // With walkers drawn in, the same episode has the same actions and other frames.
  const std::string walkers = dir + "/walkers.h5";
  auto datagen = core::Subprocess::Start(
      {ANYACT_BIN, "datagen", "nav", "--episodes", dir + "/r2r", "--split", "val_unseen", "--limit",
       "1", "--size", "32", "--distractors", "2", "--out", walkers},
      dir + ".walkers.txt");
  ASSERT_EQ(datagen.Wait(120s), 0);
  const learning::Demo plain = reader.Read(0);
  const learning::Demo drawn = learning::DatasetReader::Open(walkers).Read(0);
  EXPECT_EQ(drawn.attributes.at("distractors"), "2");
  EXPECT_EQ(drawn.actions, plain.actions);
  ASSERT_EQ(drawn.frames.size(), plain.frames.size());
  EXPECT_NE(drawn.frames, plain.frames);
  EXPECT_TRUE(plain.depth.empty()) << "depth only when asked";

  // --depth: a depth image beside every frame, the same frames, metres within the camera's range.
  const std::string deep = dir + "/depth.h5";
  auto with_depth = core::Subprocess::Start(
      {ANYACT_BIN, "datagen", "nav", "--episodes", dir + "/r2r", "--split", "val_unseen", "--limit",
       "1", "--size", "32", "--depth", "--out", deep},
      dir + ".depth.txt");
  ASSERT_EQ(with_depth.Wait(120s), 0);
  const learning::Demo depth = learning::DatasetReader::Open(deep).Read(0);
  EXPECT_EQ(depth.frames, plain.frames);
  ASSERT_EQ(depth.depth.size(), size_t(depth.num_steps) * 32 * 32);
  const auto [lo, hi] = std::minmax_element(depth.depth.begin(), depth.depth.end());
  EXPECT_GT(*lo, 0.f);
  EXPECT_LE(*hi, 30.f);
  EXPECT_LT(*lo, *hi);

  // Resuming with another split, size or walker count is refused and leaves the file as it was.
  const auto size_before = std::filesystem::file_size(file);
  for (const std::vector<std::string>& other :
       {std::vector<std::string>{"--split", "train", "--size", "32"},
        std::vector<std::string>{"--split", "val_unseen", "--size", "64"},
        std::vector<std::string>{"--split", "val_unseen", "--size", "32", "--distractors", "1"},
        std::vector<std::string>{"--split", "val_unseen", "--size", "32", "--depth"}}) {
    std::vector<std::string> args = {"/bin/sh",    "-c",         "exec \"$0\" \"$@\" 2>&1",
                                     ANYACT_BIN,   "datagen",    "nav",
                                     "--episodes", dir + "/r2r", "--limit",
                                     "6",          "--out",      file};
    args.insert(args.end(), other.begin(), other.end());
    auto refused = core::Subprocess::Start(args, dir + ".refused.txt");
    EXPECT_EQ(refused.Wait(120s), 2) << other[1] << " " << other[3];
    EXPECT_EQ(std::filesystem::file_size(file), size_before);
    EXPECT_EQ(learning::DatasetReader::Open(file).size(), 4);
  }
}

}  // namespace
}  // namespace anyact::tools
