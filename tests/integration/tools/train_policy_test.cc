// The policy verbs end to end as a user runs them, at toy size: `features`, `train policy`,
// `train decoder` (frozen and --joint), `train bc` into models folders that `eval offline` and
// `eval open-loop` run;
// resume, no silent overwrite, and clear refusals for a cache from another backbone and for
// unlabelled data.

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include <gtest/gtest.h>

#include "tests/support/anyact_runs.h"

namespace anyact::tools {
namespace {

namespace fs = std::filesystem;

using testing::ReadFile;

// The per-episode rows of an eval table.
std::vector<std::string> EpisodeRows(const std::string& log) {
  std::vector<std::string> rows;
  std::istringstream in(log);
  for (std::string line; std::getline(in, line);)
    if (line.rfind("| arm7 | spatial | ", 0) == 0 && line.find("episodes") == std::string::npos &&
        std::count(line.begin(), line.end(), '|') == 10)
      rows.push_back(line);
  return rows;
}

class TrainPolicyTest : public ::testing::Test {
 protected:
  // Demos, a toy LAM, labels and the feature cache: the state `train policy` starts from, built
  // once per test run (shared_fixture.h). The cases write only under their own dir_.
  static void SetUpTestSuite() {
    dir_ = ::testing::TempDir() + "anyact_train_policy_" + std::to_string(getpid());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    shared_ = testing::SharedFixture("train_policy", [](const std::string& d) {
      shared_ = d;
      ASSERT_EQ(Run({"datagen", "arm", "--embodiment", "arm7", "--suite", "spatial", "--task", "0",
                     "--demos", "3", "--size", "64", "--out", Data()}),
                0)
          << ReadFile(last_log_);
      fs::copy_file(Data(), Unlabelled());
      const std::vector<std::string> toy = {
          "--data",      Data(), "--steps",  "4", "--batch", "4", "--backbone-steps", "2",
          "--model-dim", "32",   "--blocks", "1", "--heads", "2", "--no-probe"};
      std::vector<std::string> s1 = {"train", "lam", "--stage", "1", "--out", Lam(1)};
      s1.insert(s1.end(), toy.begin(), toy.end());
      ASSERT_EQ(Run(s1), 0) << ReadFile(last_log_);
      std::vector<std::string> s2 = {"train", "lam",  "--stage", "2",
                                     "--out", Lam(2), "--init",  Lam(1)};
      s2.insert(s2.end(), toy.begin(), toy.end());
      ASSERT_EQ(Run(s2), 0) << ReadFile(last_log_);
      ASSERT_EQ(Run({"label", "--lam", Lam(2), "--data", Data()}), 0) << ReadFile(last_log_);
      ASSERT_EQ(
          Run({"features", "--backbone", Lam(2) + "/backbone.pt", "--data", Data(), Unlabelled()}),
          0)
          << ReadFile(last_log_);
    });
  }
  // The shared inputs: labelled demos (with features), the same unlabelled, the LAM's stages.
  static std::string Lam(int stage) { return shared_ + "/s" + std::to_string(stage); }
  static std::string Data() { return shared_ + "/arm7.h5"; }
  static std::string Unlabelled() { return shared_ + "/arm7_unlabelled.h5"; }
  static int Run(const std::vector<std::string>& args) {
    static int n = 0;
    last_log_ = dir_ + "/" + std::to_string(n++) + ".log";
    return testing::RunAnyact(args, last_log_);
  }
  static std::vector<std::string> Loop(std::vector<std::string> a, const std::string& steps) {
    for (const std::string& s :
         {std::string("--steps"), steps, std::string("--batch"), std::string("8"),
          std::string("--log-every"), std::string("2"), std::string("--checkpoint-every"),
          std::string("3"), std::string("--warmup"), std::string("1")})
      a.push_back(s);
    return a;
  }
  static std::string dir_, shared_, last_log_;
};
std::string TrainPolicyTest::dir_, TrainPolicyTest::shared_, TrainPolicyTest::last_log_;

TEST_F(TrainPolicyTest, PolicyAndDecoderMakeAModelsFolderThatEvalOfflineRuns) {
  const std::string m = dir_ + "/models";
  ASSERT_EQ(Run(Loop({"train", "policy", "--lam", Lam(2), "--data", Data(), "--out", m}, "6")), 0)
      << ReadFile(last_log_);
  for (const char* f : {"policy.pt", "policy.yaml", "backbone.pt", "words.txt", "manifest.yaml",
                        "training/policy/losses.csv", "training/policy/losses.png"})
    EXPECT_TRUE(fs::exists(m + "/" + f)) << f;
  const std::string record = ReadFile(m + "/policy.yaml");
  EXPECT_NE(record.find("git_revision:"), std::string::npos) << record;
  EXPECT_NE(record.find("val_token_accuracy"), std::string::npos) << record;
  EXPECT_NE(record.find(Data()), std::string::npos) << record;
  EXPECT_NE(ReadFile(m + "/manifest.yaml").find("trained: true"), std::string::npos);
  // 6 steps logged every 2: three rows and the header.
  const std::string csv = ReadFile(m + "/training/policy/losses.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 4) << csv;

  // No silent overwrite; --resume continues from the last checkpoint.
  EXPECT_NE(Run(Loop({"train", "policy", "--lam", Lam(2), "--data", Data(), "--out", m}, "6")), 0);
  EXPECT_NE(ReadFile(last_log_).find("--resume"), std::string::npos) << ReadFile(last_log_);
  ASSERT_EQ(Run(Loop({"train", "policy", "--lam", Lam(2), "--data", Data(), "--out", m, "--resume"},
                     "8")),
            0)
      << ReadFile(last_log_);
  EXPECT_NE(ReadFile(last_log_).find("from step 6 of 8"), std::string::npos) << ReadFile(last_log_);

  ASSERT_EQ(
      Run(Loop({"train", "decoder", "--models", m, "--embodiment", "arm7", "--data", Data()}, "4")),
      0)
      << ReadFile(last_log_);
  EXPECT_TRUE(fs::exists(m + "/decoders/arm7.pt"));
  EXPECT_NE(ReadFile(m + "/decoders/arm7.yaml").find("kind: decoder"), std::string::npos);
  EXPECT_NE(ReadFile(m + "/manifest.yaml").find("arm7: decoders/arm7.pt"), std::string::npos);
  const std::vector<std::string> eval = {"eval",
                                         "offline",
                                         "--models",
                                         m,
                                         "--embodiment",
                                         "arm7",
                                         "--suite",
                                         "spatial",
                                         "--tasks",
                                         "0",
                                         "1",
                                         "--trials",
                                         "1",
                                         "--max-steps",
                                         "16",
                                         "--temperature",
                                         "0",
                                         "--workers",
                                         "2",
                                         "--per-task"};
  // The serving path on the recorded steps: a row per action dimension.
  ASSERT_EQ(Run({"eval", "open-loop", "--models", m, "--embodiment", "arm7", "--data", Data(),
                 "--demos", "1"}),
            0)
      << ReadFile(last_log_);
  EXPECT_NE(ReadFile(last_log_).find("| gripper | "), std::string::npos) << ReadFile(last_log_);
  EXPECT_NE(Run({"eval", "open-loop", "--models", m, "--embodiment", "arm7", "--data", Data(),
                 "--demos", "0"}),
            0);
  EXPECT_NE(ReadFile(last_log_).find("--demos"), std::string::npos) << ReadFile(last_log_);
  ASSERT_EQ(Run(eval), 0) << ReadFile(last_log_);
  const std::string table = ReadFile(last_log_);
  EXPECT_NE(table.find("| arm7 | spatial | 2 |"), std::string::npos) << table;
  EXPECT_NE(table.find("| task | episodes | success rate |"), std::string::npos) << table;
  // Two worker threads give the rows one gives, state hashes included.
  std::vector<std::string> one = eval;
  one[one.size() - 2] = "1";
  ASSERT_EQ(Run(one), 0) << ReadFile(last_log_);
  EXPECT_EQ(EpisodeRows(ReadFile(last_log_)), EpisodeRows(table));
  EXPECT_EQ(EpisodeRows(table).size(), 2u) << table;
}

TEST_F(TrainPolicyTest, DirectBcNeedsNoLabelsAndServesLikeAnyModelsFolder) {
  const std::string m = dir_ + "/bc";
  ASSERT_EQ(Run(Loop({"train", "bc", "--embodiment", "arm7", "--backbone", Lam(2) + "/backbone.pt",
                      "--data", Unlabelled(), "--out", m},
                     "4")),
            0)
      << ReadFile(last_log_);
  EXPECT_NE(ReadFile(m + "/manifest.yaml").find("version: bc-arm7"), std::string::npos);
  EXPECT_NE(ReadFile(m + "/bc_arm7.yaml").find("val_l1"), std::string::npos);
  ASSERT_EQ(Run({"eval", "offline", "--models", m, "--embodiment", "arm7", "--suite", "spatial",
                 "--tasks", "0", "--max-steps", "14"}),
            0)
      << ReadFile(last_log_);
}

// --joint: policy, backbone and decoder learn together into a new folder, and the source stays as
// it was.
TEST_F(TrainPolicyTest, JointFineTuningWritesANewFolderAndLeavesTheSourceAlone) {
  const std::string src = dir_ + "/joint_src", out = dir_ + "/joint";
  ASSERT_EQ(Run(Loop({"train", "policy", "--lam", Lam(2), "--data", Data(), "--out", src}, "3")), 0)
      << ReadFile(last_log_);
  ASSERT_EQ(
      Run(Loop({"train", "decoder", "--models", src, "--embodiment", "arm7", "--data", Data()},
               "2")),
      0)
      << ReadFile(last_log_);
  const std::string policy = ReadFile(src + "/policy.pt"),
                    backbone = ReadFile(src + "/backbone.pt");
  const std::vector<std::string> joint = {
      "train",  "decoder", "--models", src, "--embodiment", "arm7",
      "--data", Data(),    "--out",    out, "--joint",      "--train-backbone"};
  ASSERT_EQ(Run(Loop(joint, "4")), 0) << ReadFile(last_log_);
  EXPECT_EQ(ReadFile(src + "/policy.pt"), policy);
  EXPECT_EQ(ReadFile(src + "/backbone.pt"), backbone);
  EXPECT_NE(ReadFile(out + "/policy.pt"), policy);
  EXPECT_NE(ReadFile(out + "/backbone.pt"), backbone);
  const std::string manifest = ReadFile(out + "/manifest.yaml");
  EXPECT_NE(manifest.find("-joint-arm7"), std::string::npos) << manifest;
  EXPECT_NE(manifest.find("arm7: decoders/arm7.pt"), std::string::npos) << manifest;
  EXPECT_NE(ReadFile(out + "/decoders/arm7.yaml").find("joint: policy fine-tuned"),
            std::string::npos);
  EXPECT_NE(ReadFile(out + "/training/joint_arm7/losses.csv").find("token_cross_entropy"),
            std::string::npos);
  // No silent overwrite; --resume continues the policy, backbone and decoder together.
  EXPECT_NE(Run(Loop(joint, "6")), 0);
  EXPECT_NE(ReadFile(last_log_).find("--resume"), std::string::npos) << ReadFile(last_log_);
  std::vector<std::string> resume = joint;
  resume.push_back("--resume");
  const std::string after4 = ReadFile(out + "/policy.pt");
  ASSERT_EQ(Run(Loop(resume, "6")), 0) << ReadFile(last_log_);
  EXPECT_NE(ReadFile(last_log_).find("from step 4 of 6"), std::string::npos) << ReadFile(last_log_);
  EXPECT_NE(ReadFile(out + "/policy.pt"), after4);
  ASSERT_EQ(Run({"eval", "offline", "--models", out, "--embodiment", "arm7", "--suite", "spatial",
                 "--tasks", "0", "--max-steps", "14"}),
            0)
      << ReadFile(last_log_);
  // Refusals name the option: the source as --out, no --out, a backbone under a frozen policy.
  for (const auto& [args, option] : std::vector<std::pair<std::vector<std::string>, std::string>>{
           {{"--out", src, "--joint", "--force"}, "--out"},
           {{"--joint"}, "--out"},
           {{"--train-backbone"}, "--train-backbone"}}) {
    std::vector<std::string> a = {"train",        "decoder", "--models", src,
                                  "--embodiment", "arm7",    "--data",   Data()};
    a.insert(a.end(), args.begin(), args.end());
    EXPECT_NE(Run(Loop(a, "2")), 0) << option;
    EXPECT_NE(ReadFile(last_log_).find(option), std::string::npos) << ReadFile(last_log_);
  }
}

// --train-backbone: the backbone learns from frames (no cache needed) and the folder ships it.
TEST_F(TrainPolicyTest, ATrainedBackboneShipsInTheModelsFolder) {
  const std::string lam_backbone = ReadFile(Lam(2) + "/backbone.pt");
  const std::string bc = dir_ + "/bc_trained";
  ASSERT_EQ(Run(Loop({"train", "bc", "--embodiment", "arm7", "--backbone", Lam(2) + "/backbone.pt",
                      "--data", Unlabelled(), "--out", bc, "--train-backbone", "--shift", "4",
                      "--loss", "l2"},
                     "4")),
            0)
      << ReadFile(last_log_);
  EXPECT_NE(ReadFile(bc + "/backbone.pt"), lam_backbone);
  EXPECT_NE(ReadFile(bc + "/bc_arm7.yaml").find("trained here, shift 4"), std::string::npos);
  EXPECT_NE(ReadFile(bc + "/bc_arm7.yaml").find("loss: l2"), std::string::npos);
  ASSERT_EQ(Run({"eval", "offline", "--models", bc, "--embodiment", "arm7", "--suite", "spatial",
                 "--tasks", "0", "--max-steps", "14"}),
            0)
      << ReadFile(last_log_);

  const std::string m = dir_ + "/policy_trained";
  const std::vector<std::string> policy = {
      "train", "policy", "--lam", Lam(2), "--data", Data(), "--out", m, "--train-backbone"};
  ASSERT_EQ(Run(Loop(policy, "3")), 0) << ReadFile(last_log_);
  const std::string after3 = ReadFile(m + "/backbone.pt");
  EXPECT_NE(after3, lam_backbone);
  std::vector<std::string> resume = policy;
  resume.push_back("--resume");
  ASSERT_EQ(Run(Loop(resume, "5")), 0) << ReadFile(last_log_);
  EXPECT_NE(ReadFile(m + "/backbone.pt"), after3);  // it went on learning from its checkpoint
  EXPECT_NE(ReadFile(m + "/policy.yaml").find("trained here"), std::string::npos);
  // A shift that would crop the whole frame away is refused with the option named.
  std::vector<std::string> wide = policy;
  wide.back() = "--force";
  wide.insert(wide.end(), {"--train-backbone", "--shift", "999"});
  EXPECT_NE(Run(Loop(wide, "2")), 0);
  EXPECT_NE(ReadFile(last_log_).find("--shift"), std::string::npos) << ReadFile(last_log_);
}

TEST_F(TrainPolicyTest, RefusesUnlabelledDataAndAnotherBackbonesFeatures) {
  EXPECT_NE(Run(Loop({"train", "policy", "--lam", Lam(2), "--data", Unlabelled(), "--out",
                      dir_ + "/unlabelled"},
                     "2")),
            0);
  EXPECT_NE(ReadFile(last_log_).find("anyact label"), std::string::npos) << ReadFile(last_log_);
  // A LAM folder whose backbone differs: the cache in the data is not its features.
  fs::create_directories(dir_ + "/other");
  fs::copy_file(Lam(1) + "/backbone.pt", dir_ + "/other/backbone.pt",
                fs::copy_options::overwrite_existing);
  std::ofstream(dir_ + "/other/backbone.pt", std::ios::app) << "x";
  EXPECT_NE(Run(Loop({"train", "policy", "--lam", dir_ + "/other", "--data", Data(), "--out",
                      dir_ + "/other_models"},
                     "2")),
            0);
  EXPECT_NE(ReadFile(last_log_).find("anyact features --force"), std::string::npos)
      << ReadFile(last_log_);
  // A seeded folder has no trained policy to decode.
  ASSERT_EQ(Run({"models", "init", "--out", dir_ + "/seeded"}), 0);
  EXPECT_NE(Run(Loop({"train", "decoder", "--models", dir_ + "/seeded", "--embodiment", "arm7",
                      "--data", Data()},
                     "2")),
            0);
  EXPECT_NE(ReadFile(last_log_).find("untrained"), std::string::npos) << ReadFile(last_log_);
}

}  // namespace
}  // namespace anyact::tools
