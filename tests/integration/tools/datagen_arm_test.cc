// `anyact datagen arm` as a user runs it, with two worker processes: the dataset holds one demo
// per initial state in job order, with the embodiment's shapes, and a second run with more demos
// resumes (the first demos are kept bit for bit, only the new ones are generated); varied demos
// are fixed by their seed.

#include <filesystem>
#include <fstream>
#include <iterator>

#include <unistd.h>

#include <gtest/gtest.h>

#include "core/subprocess.h"
#include "learning/datasets/hdf5_dataset.h"

namespace anyact::tools {
namespace {

using namespace std::chrono_literals;

TEST(DatagenArmTest, WritesFilteredDemosAcrossWorkersAndResumes) {
  const std::string dir = ::testing::TempDir() + "anyact_datagen_arm";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string file = dir + "/hand_spatial0.h5";
  std::vector<float> first_actions;
  for (const char* demos : {"2", "3"}) {
    auto datagen = core::Subprocess::Start(
        {ANYACT_BIN, "datagen", "arm", "--embodiment", "hand", "--suite", "spatial", "--task", "0",
         "--demos", demos, "--workers", "2", "--size", "32", "--out", file},
        dir + "/datagen.txt");
    ASSERT_EQ(datagen.Wait(300s), 0);
    const learning::DatasetReader reader = learning::DatasetReader::Open(file);
    if (first_actions.empty()) {
      ASSERT_EQ(reader.size(), 2);
      first_actions = reader.Read(1).actions;
    }
  }
  const learning::DatasetReader reader = learning::DatasetReader::Open(file);
  ASSERT_EQ(reader.size(), 3);
  for (int i = 0; i < 3; ++i) {
    const learning::Demo d = reader.Read(i);
    EXPECT_EQ(d.attributes.at("init_index"), std::to_string(i));  // merged in job order
    EXPECT_EQ(d.embodiment, "hand");
    EXPECT_EQ(d.camera, "handview");
    EXPECT_EQ(d.action_dim, 5);
    EXPECT_EQ(d.proprio_dim, 8);
    EXPECT_EQ(d.frames.size(), static_cast<size_t>(d.num_steps) * 32 * 32 * 3);
    EXPECT_EQ(d.attributes.at("actions_used"), "false");
    EXPECT_NE(d.embodiment_id, 0u);
    EXPECT_TRUE(d.success);
  }
  EXPECT_EQ(reader.Read(1).actions, first_actions);
  std::ifstream log(dir + "/datagen.txt");
  const std::string text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("resuming, 2 of 3 jobs were already done"), std::string::npos) << text;
  // No part files are left behind.
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    EXPECT_EQ(entry.path().string().find(".part-"), std::string::npos) << entry.path();
  }
}

// Every demo has a picture, not only the first task's: a worker that moves to the next task
// makes a new renderer (it once drew black frames from then on).
TEST(DatagenArmTest, EveryTaskOfAWorkerGetsRenderedFrames) {
  const std::string dir = ::testing::TempDir() + "anyact_datagen_arm_tasks";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string file = dir + "/arm7_tasks.h5";
  auto datagen = core::Subprocess::Start(
      {ANYACT_BIN, "datagen", "arm", "--embodiment", "arm7", "--suite", "spatial", "--task", "0",
       "1", "2", "--demos", "1", "--workers", "1", "--size", "32", "--out", file},
      dir + "/datagen.txt");
  ASSERT_EQ(datagen.Wait(300s), 0);
  const learning::DatasetReader reader = learning::DatasetReader::Open(file);
  ASSERT_EQ(reader.size(), 3);
  for (int i = 0; i < 3; ++i) {
    const learning::Demo d = reader.Read(i);
    const size_t frame = 32 * 32 * 3;
    for (int t : {0, d.num_steps / 2, d.num_steps - 1}) {
      int64_t sum = 0;
      for (size_t j = 0; j < frame; ++j) sum += d.frames[t * frame + j];
      EXPECT_GT(sum / static_cast<int64_t>(frame), 20) << "task " << i << " step " << t;
    }
  }
}

// A varied demo is fixed by the seed and its job, not by which worker ran it.
TEST(DatagenArmTest, VariedDemosDependOnTheSeedNotOnTheWorkers) {
  const std::string dir =
      ::testing::TempDir() + "anyact_datagen_arm_varied_" + std::to_string(::getpid());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  auto run = [&](const std::string& name, const char* workers, const char* variation) {
    const std::string file = dir + "/" + name + ".h5";
    auto datagen = core::Subprocess::Start(
        {ANYACT_BIN, "datagen", "arm", "--embodiment", "arm7",  "--suite",     "spatial", "--task",
         "0",        "--demos", "2",   "--workers",    workers, "--variation", variation, "--seed",
         "5",        "--size",  "16",  "--out",        file},
        dir + "/" + name + ".txt");
    EXPECT_EQ(datagen.Wait(300s), 0) << name;
    return learning::DatasetReader::Open(file);
  };
  const learning::DatasetReader two = run("two_workers", "2", "1");
  const learning::DatasetReader one = run("one_worker", "1", "1");
  const learning::DatasetReader exact = run("exact", "1", "0");
  ASSERT_EQ(two.size(), 2);
  ASSERT_EQ(one.size(), 2);
  ASSERT_EQ(exact.size(), 2);
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(two.Read(i).actions, one.Read(i).actions) << "demo " << i;
    EXPECT_NE(two.Read(i).actions, exact.Read(i).actions) << "demo " << i;
  }
  // A bad variation is refused before any work, naming the flag.
  auto bad = core::Subprocess::Start({"/bin/sh", "-c",
                                      std::string(ANYACT_BIN) +
                                          " datagen arm --variation 1.5 --out bad.h5 >" + dir +
                                          "/bad.txt 2>&1"});
  EXPECT_EQ(bad.Wait(60s), 2);
  std::ifstream log(dir + "/bad.txt");
  const std::string text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("--variation"), std::string::npos) << text;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace anyact::tools
