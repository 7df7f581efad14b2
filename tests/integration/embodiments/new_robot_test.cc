// The new-robot path from the outside, through the anyact binary: `anyact new robot` copies the
// template and registers it; `anyact datagen robot` records a robot's expert demos. Both refuse a
// mistake before writing anything.
#include <filesystem>
#include <map>
#include <string>

#include <gtest/gtest.h>

#include "embodiments/sdk/embodiment_spec.h"
#include "learning/datasets/hdf5_dataset.h"
#include "learning/decoders/latent_decoder.h"
#include "tests/support/anyact_runs.h"

namespace anyact {
namespace {

namespace fs = std::filesystem;
using testing::ReadFile;
using testing::RunAnyact;

class NewRobotTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = ::testing::TempDir() + "new_robot_" + std::to_string(getpid());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    // A copy of the embodiments folder: the template and the registration list.
    fs::copy(embodiments::sdk::EmbodimentsDir(), dir_ + "/embodiments",
             fs::copy_options::recursive);
  }
  void TearDown() override { fs::remove_all(dir_); }
  int Run(const std::vector<std::string>& args) { return RunAnyact(args, log_ = dir_ + "/log"); }
  std::string dir_, log_;
};

TEST_F(NewRobotTest, CopiesTheTemplateRenamedAndRegistersIt) {
  const std::string emb = dir_ + "/embodiments";
  ASSERT_EQ(Run({"new", "robot", "rover", "--dir", emb}), 0) << ReadFile(log_);
  // Every template file, with the template's names replaced.
  for (const char* f : {"spec.yaml", "binding.cc", "CMakeLists.txt", "README.md"})
    EXPECT_TRUE(fs::is_regular_file(emb + "/rover/" + f)) << f;
  const std::string binding = ReadFile(emb + "/rover/binding.cc");
  EXPECT_NE(binding.find("ANYACT_ROBOT_BINDING(rover)"), std::string::npos);
  EXPECT_NE(binding.find("namespace anyact::embodiments::rover {"), std::string::npos);
  EXPECT_EQ(binding.find("template_robot"), std::string::npos);
  EXPECT_NE(ReadFile(emb + "/rover/CMakeLists.txt").find("add_library(anyact_robot_rover"),
            std::string::npos);
  EXPECT_EQ(embodiments::sdk::LoadEmbodimentSpecFile(emb + "/rover/spec.yaml").name, "rover");
  // One registration line, after the others.
  const std::string cmake = ReadFile(emb + "/CMakeLists.txt");
  const size_t line = cmake.find("\nanyact_robot(rover)\n");
  ASSERT_NE(line, std::string::npos) << cmake;
  EXPECT_EQ(cmake.find("anyact_robot(rover)", line + 2), std::string::npos) << "twice";
  EXPECT_LT(cmake.rfind("\nanyact_robot(template)\n"), line);
  // Again: refused, and the list keeps one line.
  EXPECT_NE(Run({"new", "robot", "rover", "--dir", emb}), 0);
  EXPECT_NE(ReadFile(log_).find("NAME=rover: already exists"), std::string::npos) << ReadFile(log_);
  EXPECT_EQ(ReadFile(emb + "/CMakeLists.txt"), cmake);
}

TEST_F(NewRobotTest, ABadNameWritesNothing) {
  const std::string emb = dir_ + "/embodiments";
  const std::string cmake = ReadFile(emb + "/CMakeLists.txt");
  for (const char* name : {"Rover", "2wheels", "class", "a-b", "template"}) {
    EXPECT_NE(Run({"new", "robot", name, "--dir", emb}), 0) << name;
    EXPECT_NE(ReadFile(log_).find(std::string("NAME=") + name), std::string::npos)
        << ReadFile(log_);
  }
  EXPECT_EQ(ReadFile(emb + "/CMakeLists.txt"), cmake);
  EXPECT_FALSE(fs::exists(emb + "/Rover"));
  EXPECT_FALSE(fs::exists(emb + "/class"));
}

TEST_F(NewRobotTest, DatagenRobotRecordsTheExpertsDemosFromStatesTheEvaluationDoesNotUse) {
  const std::string out = dir_ + "/reach.h5";
  // --demos counts per task, as `datagen arm` does: 2 for each of reach's 4 tasks.
  ASSERT_EQ(Run({"datagen", "robot", "--embodiment", "template", "--suite", "reach", "--demos", "2",
                 "--out", out}),
            0)
      << ReadFile(log_);
  EXPECT_NE(ReadFile(log_).find("| template | reach | 8 | 100.0% | 8 |"), std::string::npos)
      << ReadFile(log_);
  const learning::DatasetReader reader = learning::DatasetReader::Open(out);
  ASSERT_EQ(reader.size(), 8);
  std::map<std::string, int> per_task;
  for (int i = 0; i < reader.size(); ++i) ++per_task[reader.Read(i).attributes.at("task_id")];
  EXPECT_EQ(per_task, (std::map<std::string, int>{{"0", 2}, {"1", 2}, {"2", 2}, {"3", 2}}));
  EXPECT_EQ(reader.attributes().at("generator"), "anyact datagen robot");
  for (int i = 0; i < reader.size(); ++i) {
    const learning::Demo d = reader.Read(i);
    EXPECT_EQ(d.embodiment, "template");
    EXPECT_TRUE(d.success);
    EXPECT_GE(std::stoi(d.attributes.at("init_index")), 1000) << "an evaluation state";
    EXPECT_EQ(d.latent.num_tokens, 0) << "tokens come from `anyact label`, not zeros";
    EXPECT_EQ(d.action_dim, 2);
    EXPECT_GT(d.num_steps, 1);
  }
  // An existing file is refused, and left as it was.
  const auto size = fs::file_size(out);
  EXPECT_NE(Run({"datagen", "robot", "--embodiment", "template", "--suite", "reach", "--demos", "2",
                 "--out", out}),
            0);
  EXPECT_NE(ReadFile(log_).find("--out=" + out + ": exists"), std::string::npos) << ReadFile(log_);
  EXPECT_EQ(fs::file_size(out), size);
  // A robot whose binding has no expert: refused before any file is made.
  EXPECT_NE(Run({"datagen", "robot", "--embodiment", "planar_nav", "--demos", "2", "--out",
                 dir_ + "/nav.h5"}),
            0);
  EXPECT_NE(ReadFile(log_).find("has no expert"), std::string::npos) << ReadFile(log_);
  EXPECT_FALSE(fs::exists(dir_ + "/nav.h5"));
}

// The guide's chain for a robot added through the template (docs/adding-a-robot.md, steps 3-6):
// its expert's demos, the shipped backbone's features and LAM's labels, a decoder on a copy of the
// shipped models, and episodes evaluated with it.
TEST_F(NewRobotTest, TheGuidesChainTrainsADecoderThatRuns) {
  const std::string data = dir_ + "/dd.h5", models = dir_ + "/models";
  // Three long episodes of the train split (147-166 steps): a stop on under 1% of the steps.
  ASSERT_EQ(Run({"datagen", "robot", "--embodiment", "diff_drive", "--tasks", "34,72,102",
                 "--demos", "3", "--nav-scale", "0.05", "--out", data}),
            0)
      << ReadFile(log_);
  const std::string shipped = std::string(ANYACT_SOURCE_DIR) + "/models/default";
  ASSERT_EQ(Run({"features", "--backbone", shipped + "/backbone.pt", "--data", data}), 0)
      << ReadFile(log_);
  ASSERT_EQ(Run({"label", "--lam", shipped + "/lam", "--data", data}), 0) << ReadFile(log_);
  fs::copy(shipped, models, fs::copy_options::recursive);
  fs::remove(models + "/decoders/diff_drive.pt");
  ASSERT_EQ(Run({"train", "decoder", "--models", models, "--embodiment", "diff_drive", "--data",
                 data, "--steps", "20", "--warmup", "2", "--log-every", "10", "--threads", "1"}),
            0)
      << ReadFile(log_);
  // The stop is 1 on about 1% of the steps, below the 99th percentile that scales the other
  // values: it keeps its two states, so the decoder can command it.
  const learning::decoders::LatentDecoder d =
      learning::decoders::LoadDecoder(models + "/decoders/diff_drive.pt");
  EXPECT_EQ(d->action_low()[2].item<float>(), 0.0f);
  EXPECT_EQ(d->action_high()[2].item<float>(), 1.0f);
  ASSERT_EQ(Run({"eval", "offline", "--models", models, "--embodiment", "diff_drive", "--nav",
                 "val_unseen", "--nav-scale", "0.05", "--trials", "2", "--max-steps", "40",
                 "--temperature", "0"}),
            0)
      << ReadFile(log_);
  EXPECT_NE(ReadFile(log_).find("| diff_drive | val_unseen | 2 |"), std::string::npos)
      << ReadFile(log_);
}

}  // namespace
}  // namespace anyact
