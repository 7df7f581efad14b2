// `anyact datagen arm` as a user runs it, with two worker processes: the dataset holds one demo
// per initial state in job order, with the embodiment's shapes, and a second run with more demos
// resumes (the first demos are kept bit for bit, only the new ones are generated); varied demos
// are fixed by their seed.

#include <signal.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "core/subprocess.h"
#include "learning/datasets/hdf5_dataset.h"
#include "tests/support/anyact_runs.h"
#include "tests/support/demo_mark.h"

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
    if (first_actions.empty()) {
      {
        const learning::DatasetReader reader = learning::DatasetReader::Open(file);
        ASSERT_EQ(reader.size(), 2);
        first_actions = reader.Read(1).actions;
      }
      testing::MarkDemo(file, 0, "kept 0");
      testing::MarkDemo(file, 1, "kept 1");
    }
  }
  const learning::DatasetReader reader = learning::DatasetReader::Open(file);
  ASSERT_EQ(reader.size(), 3);
  for (int i = 0; i < 3; ++i) {
    const learning::Demo d = reader.Read(i);
    // Demo states, never evaluation states (0..49), merged in job order.
    EXPECT_EQ(d.attributes.at("init_index"), std::to_string(1000 + i));
    EXPECT_EQ(d.embodiment, "hand");
    EXPECT_EQ(d.camera, "handview");
    EXPECT_EQ(d.action_dim, 5);
    EXPECT_EQ(d.proprio_dim, 8);
    EXPECT_EQ(d.frames.size(), static_cast<size_t>(d.num_steps) * 32 * 32 * 3);
    EXPECT_EQ(d.attributes.at("actions_used"), "false");
    EXPECT_NE(d.embodiment_id, 0u);
    EXPECT_TRUE(d.success);
    EXPECT_GT(std::stoi(d.attributes.at("perturbed_steps")), 0);  // recovery is on by default
  }
  EXPECT_EQ(reader.Read(1).actions, first_actions);
  // The first two demos were kept from the first run, not made again; the third is new.
  auto mark = [&](int i) {
    const auto a = reader.Read(i).attributes;
    const auto it = a.find(testing::kDemoMark);
    return it == a.end() ? std::string() : it->second;
  };
  EXPECT_EQ(mark(0), "kept 0");
  EXPECT_EQ(mark(1), "kept 1");
  EXPECT_EQ(mark(2), "");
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
  const std::string file = dir + "/not/yet/arm7_tasks.h5";  // datagen makes the folders
  auto datagen = core::Subprocess::Start(
      {ANYACT_BIN, "datagen",   "arm", "--embodiment", "arm7",  "--suite",   "spatial", "--task",
       "0",        "1",         "2",   "--demos",      "1",     "--workers", "1",       "--size",
       "32",       "--perturb", "0",   "--wrist",      "--out", file},
      dir + "/datagen.txt");
  ASSERT_EQ(datagen.Wait(300s), 0);
  const learning::DatasetReader reader = learning::DatasetReader::Open(file);
  ASSERT_EQ(reader.size(), 3);
  for (int i = 0; i < 3; ++i) {
    const learning::Demo d = reader.Read(i);
    ASSERT_EQ(d.views.count("wristview"), 1u) << "task " << i;
    const size_t frame = 32 * 32 * 3;
    for (const std::vector<uint8_t>* frames : {&d.frames, &d.views.at("wristview")}) {
      ASSERT_EQ(frames->size(), d.num_steps * frame);
      for (int t : {0, d.num_steps / 2, d.num_steps - 1}) {
        int64_t sum = 0;
        for (size_t j = 0; j < frame; ++j) sum += (*frames)[t * frame + j];
        EXPECT_GT(sum / static_cast<int64_t>(frame), 20) << "task " << i << " step " << t;
      }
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

// A resume with other settings is refused before any work, naming the setting and both values,
// and the file is left as it was; the same settings resume.
TEST(DatagenArmTest, AResumeWithOtherSettingsIsRefusedAndTheFileIsUnchanged) {
  const std::string dir =
      ::testing::TempDir() + "anyact_datagen_arm_settings_" + std::to_string(::getpid());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string file = dir + "/arm7.h5";
  auto run = [&](std::vector<std::string> more) {
    std::vector<std::string> args = {"/bin/sh",
                                     "-c",
                                     "exec \"$0\" \"$@\" 2>&1",
                                     ANYACT_BIN,
                                     "datagen",
                                     "arm",
                                     "--embodiment",
                                     "arm7",
                                     "--suite",
                                     "spatial",
                                     "--task",
                                     "0",
                                     "--workers",
                                     "1",
                                     "--out",
                                     file};
    args.insert(args.end(), more.begin(), more.end());
    auto p = core::Subprocess::Start(args, dir + "/out.txt");
    const int rc = p.Wait(300s);
    std::ifstream log(dir + "/out.txt");
    return std::make_pair(
        rc, std::string((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>()));
  };
  ASSERT_EQ(run({"--demos", "1", "--size", "16"}).first, 0);
  const auto size_before = std::filesystem::file_size(file);
  const auto time_before = std::filesystem::last_write_time(file);
  struct Case {
    std::vector<std::string> args;
    std::string setting, was;
  };
  for (const Case& c : {Case{{"--size", "32"}, "--size", "16"},
                        Case{{"--size", "16", "--perturb", "0"}, "--perturb", "0.150000"},
                        Case{{"--size", "16", "--variation", "0.5"}, "--variation", "0.000000"},
                        Case{{"--size", "16", "--suite", "goal"}, "--suite", "spatial"},
                        Case{{"--size", "16", "--wrist"}, "--wrist", "false"}}) {
    std::vector<std::string> args = {"--demos", "2"};
    args.insert(args.end(), c.args.begin(), c.args.end());
    const auto [rc, text] = run(args);
    EXPECT_EQ(rc, 2) << text;
    EXPECT_NE(text.find(c.setting), std::string::npos) << text;
    EXPECT_NE(text.find(c.was), std::string::npos) << text;
    EXPECT_EQ(std::filesystem::file_size(file), size_before);
    EXPECT_EQ(std::filesystem::last_write_time(file), time_before);
  }
  ASSERT_EQ(run({"--demos", "2", "--size", "16"}).first, 0);
  EXPECT_EQ(learning::DatasetReader::Open(file).size(), 2);
  std::filesystem::remove_all(dir);
}

// The pids of running processes whose command line holds every one of `parts`.
std::vector<pid_t> ProcessesWith(const std::vector<std::string>& parts) {
  std::vector<pid_t> out;
  for (const auto& e : std::filesystem::directory_iterator("/proc")) {
    const std::string name = e.path().filename();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    const std::string cmd = testing::ReadFile((e.path() / "cmdline").string());
    bool all = !cmd.empty();
    for (const std::string& p : parts) all = all && cmd.find(p) != std::string::npos;
    if (all) out.push_back(static_cast<pid_t>(std::stoi(name)));
  }
  return out;
}

// A worker killed mid-run: the parent stops the other, says which worker ended how and that a
// rerun resumes, and the rerun does resume; one progress bar counts every worker's jobs.
TEST(DatagenArmTest, AKilledWorkerIsReportedAndTheRerunResumes) {
  const std::string dir = ::testing::TempDir() + "anyact_datagen_arm_kill";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string file = dir + "/k.h5", log = dir + "/run.txt";
  const std::string cmd = std::string(ANYACT_BIN) +
                          " datagen arm --embodiment arm7 --suite spatial --task 0 1 2 3 --demos 3"
                          " --workers 2 --size 32 --out " +
                          file + " >" + log + " 2>&1";
  auto run = core::Subprocess::Start({"/bin/sh", "-c", cmd});
  // Worker 1, once it has finished a job.
  std::vector<pid_t> worker;
  const auto end = std::chrono::steady_clock::now() + 120s;
  while (std::chrono::steady_clock::now() < end && run.Running()) {
    worker = ProcessesWith({file, "--shard", "1/2"});
    if (!worker.empty() && testing::ReadFile(file + ".log.1").find("job ") != std::string::npos)
      break;
    std::this_thread::sleep_for(20ms);
  }
  ASSERT_EQ(worker.size(), 1u) << testing::ReadFile(log);
  ASSERT_EQ(::kill(worker[0], SIGKILL), 0);
  EXPECT_EQ(run.Wait(120s), 1) << testing::ReadFile(log);
  const std::string first = testing::ReadFile(log);
  EXPECT_NE(first.find("worker 1 of 2 was killed by signal 9"), std::string::npos) << first;
  // On a line of its own, not after the progress bar's last redraw.
  EXPECT_NE(first.find("\ndatagen arm: worker 1 of 2"), std::string::npos) << first;
  EXPECT_NE(first.find("rerun the same command to resume"), std::string::npos) << first;
  EXPECT_TRUE(ProcessesWith({file, "--shard"}).empty()) << "a worker outlived its parent";

  auto again = core::Subprocess::Start({"/bin/sh", "-c", cmd});
  ASSERT_EQ(again.Wait(300s), 0) << testing::ReadFile(log);
  const std::string second = testing::ReadFile(log);
  int done = -1, total = -1;
  const size_t at = second.find("resuming, ");
  ASSERT_NE(at, std::string::npos) << second;
  ASSERT_EQ(std::sscanf(second.c_str() + at, "resuming, %d of %d jobs", &done, &total), 2);
  EXPECT_EQ(total, 12);
  EXPECT_GE(done, 1);
  // The bar of the rerun ends at every job left, over both workers.
  const std::string bar = std::to_string(total - done) + "/" + std::to_string(total - done);
  EXPECT_NE(second.find(bar + "  "), std::string::npos) << "no bar ending at " << bar;
  std::filesystem::remove_all(dir);
}

// A failure only a worker meets (a full disk: files may grow to 256 KiB, and SIGXFSZ is ignored so
// the write fails instead of killing the writer): the worker's own words reach the user's terminal,
// before the parent's line that names the worker.
TEST(DatagenArmTest, AWorkersOwnErrorReachesTheUsersTerminal) {
  const std::string dir = ::testing::TempDir() + "anyact_datagen_arm_full";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string file = dir + "/full.h5", log = dir + "/run.txt";
  const std::string cmd = std::string("trap '' XFSZ; ulimit -f 256; exec ") + ANYACT_BIN +
                          " datagen arm --embodiment arm7 --suite spatial --task 0 --demos 2"
                          " --workers 1 --size 64 --out " +
                          file + " >" + log + " 2>&1";
  auto run = core::Subprocess::Start({"/bin/sh", "-c", cmd});
  EXPECT_EQ(run.Wait(300s), 1) << testing::ReadFile(log);
  const std::string text = testing::ReadFile(log);
  // HDF5's own exit handler used to crash on the failed file: "killed by signal 11" instead.
  const size_t own = text.find("full.h5.part-0: data/demo_0"),
               parent = text.find("worker 0 of 1 ended with exit code 1 (its error is above)");
  ASSERT_NE(own, std::string::npos) << text;
  EXPECT_NE(text.find("File too large", own), std::string::npos) << text;
  ASSERT_NE(parent, std::string::npos) << text;
  EXPECT_LT(own, parent) << text;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace anyact::tools
