// The LAM verbs end to end as a user runs them, at toy size: datagen of two embodiments (an arm
// and the action-free hand), `train lam` stage 1, resume, stage 2, the Genie and pixel-target
// variants, `label` into the datasets (tokens from frames, actions untouched), `lam inspect`,
// and a clear error for bad input.

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "core/subprocess.h"
#include "learning/datasets/hdf5_dataset.h"
#include "tests/support/shared_fixture.h"

namespace anyact::tools {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

std::string Slurp(const std::string& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

class LamToolsTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // CTest runs each case as its own process, in parallel: one folder per process.
    dir_ = ::testing::TempDir() + "anyact_lam_tools_" + std::to_string(getpid());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    // The demos are made once per test run and copied: the cases label them in place.
    const std::string demos = testing::SharedFixture("lam_tools_demos", [](const std::string& d) {
      for (const char* e : {"arm7", "hand"}) {
        ASSERT_EQ(Run({"datagen", "arm", "--embodiment", e, "--suite", "spatial", "--task", "0",
                       "--demos", "2", "--size", "64", "--out", d + "/" + e + ".h5"}),
                  0)
            << Slurp(last_log_);
      }
    });
    for (const char* e : {"arm7", "hand"}) fs::copy_file(demos + "/" + e + ".h5", File(e));
  }
  static std::string File(const std::string& embodiment) { return dir_ + "/" + embodiment + ".h5"; }
  // Runs anyact with args; stdout and stderr go to dir_/<n>.log.
  static int Run(std::vector<std::string> args) {
    static int n = 0;
    last_log_ = dir_ + "/" + std::to_string(n++) + ".log";
    std::string cmd = std::string(ANYACT_BIN);
    for (const std::string& a : args) cmd += " '" + a + "'";
    return core::Subprocess::Start({"/bin/sh", "-c", cmd + " >" + last_log_ + " 2>&1"}).Wait(600s);
  }
  // The toy model: small and few steps, so the test measures plumbing, not learning.
  static std::vector<std::string> Train(const std::string& stage, const std::string& out,
                                        std::vector<std::string> extra = {}) {
    std::vector<std::string> a = {"train",      "lam",
                                  "--stage",    stage,
                                  "--out",      dir_ + "/" + out,
                                  "--data",     File("arm7"),
                                  File("hand"), "--steps",
                                  "6",          "--batch",
                                  "4",          "--log-every",
                                  "2",          "--checkpoint-every",
                                  "3",          "--backbone-steps",
                                  "2",          "--model-dim",
                                  "32",         "--blocks",
                                  "1",          "--heads",
                                  "2",          "--warmup",
                                  "1"};
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  }
  static std::string dir_, last_log_;
};
std::string LamToolsTest::dir_, LamToolsTest::last_log_;

TEST_F(LamToolsTest, TrainsBothStagesLabelsTheDatasetsAndInspects) {
  ASSERT_EQ(Run(Train("1", "s1")), 0) << Slurp(last_log_);
  for (const char* f : {"lam.pt", "backbone.pt", "vocab.txt", "losses.csv", "losses.png",
                        "train_config.yaml", "checkpoint.pt"}) {
    EXPECT_TRUE(fs::exists(dir_ + "/s1/" + f)) << f;
  }
  EXPECT_FALSE(cv::imread(dir_ + "/s1/losses.png").empty());
  EXPECT_NE(Slurp(dir_ + "/s1/train_config.yaml").find("window_s: 1"), std::string::npos);
  const std::string log = Slurp(last_log_);
  EXPECT_NE(log.find("| arm7 | 20.000000 | 20 | 2 |"), std::string::npos) << log;
  EXPECT_NE(log.find("| hand |"), std::string::npos) << log;

  // The same command again, without --resume or --force, is refused and changes nothing.
  const std::string csv_before = Slurp(dir_ + "/s1/losses.csv");
  EXPECT_EQ(Run(Train("1", "s1")), 2);
  EXPECT_NE(Slurp(last_log_).find("--resume"), std::string::npos) << Slurp(last_log_);
  EXPECT_EQ(Slurp(dir_ + "/s1/losses.csv"), csv_before);

  // Resume to 10 steps: the CSV continues without repeating a step.
  auto more = Train("1", "s1", {"--resume"});
  more[std::find(more.begin(), more.end(), "--steps") - more.begin() + 1] = "10";
  ASSERT_EQ(Run(more), 0) << Slurp(last_log_);
  EXPECT_NE(Slurp(last_log_).find("resuming"), std::string::npos) << Slurp(last_log_);
  EXPECT_NE(Slurp(last_log_).find("from step 6 of 10"), std::string::npos) << Slurp(last_log_);
  std::ifstream csv(dir_ + "/s1/losses.csv");
  std::string line;
  std::getline(csv, line);
  std::vector<int> steps;
  while (std::getline(csv, line)) steps.push_back(std::stoi(line));
  EXPECT_EQ(steps, (std::vector<int>{2, 4, 6, 8, 10}));
  // Weights, optimizer state and batches were restored: the resumed rows are the rows of one
  // straight 10-step run (a restart from the weights alone, fresh AdamW moments, drifts off).
  auto straight = Train("1", "s1_straight");
  straight[std::find(straight.begin(), straight.end(), "--steps") - straight.begin() + 1] = "10";
  ASSERT_EQ(Run(straight), 0) << Slurp(last_log_);
  auto without_rate = [](const std::string& text) {  // steps_per_s, the last column, is timing
    std::string out;
    std::istringstream in(text);
    for (std::string row; std::getline(in, row);) out += row.substr(0, row.rfind(',')) + "\n";
    return out;
  };
  EXPECT_EQ(without_rate(Slurp(dir_ + "/s1/losses.csv")),
            without_rate(Slurp(dir_ + "/s1_straight/losses.csv")));

  ASSERT_EQ(Run(Train("2", "s2", {"--init", dir_ + "/s1"})), 0) << Slurp(last_log_);
  EXPECT_NE(Slurp(last_log_).find("| TC (stage 2) | arm7 | R^2 |"), std::string::npos);
  EXPECT_NE(Slurp(last_log_).find("frozen stage-1 encoder"), std::string::npos);  // the default

  // Labels: every step gets 4 codes from the stage-2 codebook, history is the codes k earlier.
  const learning::Demo before = learning::DatasetReader::Open(File("hand")).Read(1);
  ASSERT_EQ(Run({"label", "--lam", dir_ + "/s2", "--data", File("arm7"), File("hand")}), 0)
      << Slurp(last_log_);
  EXPECT_NE(Slurp(last_log_).find("| hand | 2 |"), std::string::npos) << Slurp(last_log_);
  for (const char* e : {"arm7", "hand"}) {
    const learning::DatasetReader reader = learning::DatasetReader::Open(File(e));
    for (int i = 0; i < reader.size(); ++i) {
      const learning::Demo d = reader.Read(i);
      const learning::LatentLabels& l = d.latent;
      ASSERT_EQ(l.num_tokens, 4);
      EXPECT_EQ(l.num_codes, 16);
      EXPECT_EQ(l.k, 20);  // 1 s at 20 Hz, both embodiments
      ASSERT_EQ(l.tokens.size(), static_cast<size_t>(d.num_steps) * 4);
      EXPECT_NE(l.model.find("task-centric"), std::string::npos) << l.model;
      for (int t = 0; t < d.num_steps; ++t) {
        for (int j = 0; j < 4; ++j) {
          const int32_t c = l.tokens[t * 4 + j];
          EXPECT_TRUE(c >= 0 && c < 16) << c;
          EXPECT_EQ(l.history[t * 4 + j], t < 20 ? -1 : l.tokens[(t - 20) * 4 + j]);
        }
      }
    }
  }
  const learning::Demo after = learning::DatasetReader::Open(File("hand")).Read(1);
  EXPECT_EQ(after.actions, before.actions);
  EXPECT_EQ(after.frames, before.frames);

  // With the LAM backbone's features cached, labelling reads them instead of the frames and
  // writes the very same tokens.
  const learning::Demo from_frames = learning::DatasetReader::Open(File("arm7")).Read(0);
  ASSERT_EQ(Run({"features", "--backbone", dir_ + "/s2/backbone.pt", "--data", File("arm7")}), 0)
      << Slurp(last_log_);
  ASSERT_EQ(Run({"label", "--lam", dir_ + "/s2", "--data", File("arm7"), File("hand")}), 0)
      << Slurp(last_log_);
  EXPECT_NE(Slurp(last_log_).find("arm7.h5: 2 of 2 demos labelled from the feature cache"),
            std::string::npos)
      << Slurp(last_log_);
  EXPECT_NE(Slurp(last_log_).find("hand.h5: 0 of"), std::string::npos) << Slurp(last_log_);
  const learning::Demo from_cache = learning::DatasetReader::Open(File("arm7")).Read(0);
  EXPECT_EQ(from_cache.latent.tokens, from_frames.latent.tokens);

  ASSERT_EQ(Run({"lam", "inspect", "--lam", dir_ + "/s2", "--data", File("arm7"), File("hand"),
                 "--out", dir_ + "/grid.png", "--rows", "3", "--cols", "4", "--cell", "48"}),
            0)
      << Slurp(last_log_);
  const cv::Mat grid = cv::imread(dir_ + "/grid.png");
  ASSERT_FALSE(grid.empty());
  EXPECT_GT(grid.rows, 48);
  EXPECT_NE(Slurp(last_log_).find("| 0 | ["), std::string::npos) << Slurp(last_log_);
}

TEST_F(LamToolsTest, GenieAndPixelTargetVariantsTrain) {
  ASSERT_EQ(Run(Train("1", "genie", {"--variant", "genie", "--queries", "2"})), 0)
      << Slurp(last_log_);
  EXPECT_NE(Slurp(last_log_).find("| genie (all change) | arm7 |"), std::string::npos);
  EXPECT_NE(Slurp(dir_ + "/genie/train_config.yaml").find("queries: 2"), std::string::npos);
  ASSERT_EQ(Run(Train("1", "pixels", {"--target", "pixels"})), 0) << Slurp(last_log_);
  EXPECT_NE(Slurp(last_log_).find("| TI (stage 1) | arm7 |"), std::string::npos);
  // Stage 2 keeps stage 1's pixel target; here with one encoder for both codebooks.
  ASSERT_EQ(Run(Train("2", "pixels2", {"--init", dir_ + "/pixels", "--ti-encoder", "shared"})), 0)
      << Slurp(last_log_);
  EXPECT_EQ(Slurp(last_log_).find("frozen stage-1 encoder"), std::string::npos);
  // A frozen-encoder stage 2 whose TC encoder and decoder start from new weights; no probe.
  ASSERT_EQ(
      Run(Train("2", "pixels2f", {"--init", dir_ + "/pixels", "--tc-init", "fresh", "--no-probe"})),
      0)
      << Slurp(last_log_);
  EXPECT_NE(Slurp(last_log_).find("frozen stage-1 encoder"), std::string::npos);
  EXPECT_NE(Slurp(last_log_).find("| 2 | 6 |"), std::string::npos) << Slurp(last_log_);
  EXPECT_EQ(Slurp(last_log_).find("| TC (stage 2) |"), std::string::npos) << Slurp(last_log_);
  const std::string config = Slurp(dir_ + "/pixels2f/train_config.yaml");
  EXPECT_NE(config.find("tc_init: fresh"), std::string::npos);
  EXPECT_NE(config.find("model_dim: 32\nblocks: 1\nheads: 2\nqueries: 4"), std::string::npos)
      << config;
  // Stage 2 takes stage 1's sizes: a size flag that disagrees is refused, naming it.
  EXPECT_EQ(Run(Train("2", "pixels2q", {"--init", dir_ + "/pixels", "--queries", "2"})), 2);
  EXPECT_NE(Slurp(last_log_).find("--queries"), std::string::npos) << Slurp(last_log_);
  EXPECT_NE(Slurp(last_log_).find("has 4"), std::string::npos) << Slurp(last_log_);
}

TEST_F(LamToolsTest, ProbeComparesFoldersOnTheSameData) {
  ASSERT_EQ(Run(Train("1", "probe1")), 0) << Slurp(last_log_);
  ASSERT_EQ(Run(Train("1", "probe_genie",
                      {"--variant", "genie", "--backbone", dir_ + "/probe1/backbone.pt"})),
            0)
      << Slurp(last_log_);
  // Stage 2 with the frozen stage-1 encoder reads the instruction through its stage-1 vocabulary.
  ASSERT_EQ(Run(Train("2", "probe2f", {"--init", dir_ + "/probe1", "--ti-encoder", "frozen"})), 0)
      << Slurp(last_log_);
  ASSERT_EQ(Run({"lam", "probe", "--lam", dir_ + "/probe1", dir_ + "/probe_genie",
                 dir_ + "/probe2f", "--data", File("arm7"), File("hand"), "--policy", "--history"}),
            0)
      << Slurp(last_log_);
  const std::string log = Slurp(last_log_);
  EXPECT_NE(log.find("(task-irrelevant codebook)"), std::string::npos) << log;
  EXPECT_NE(log.find("(genie codebook)"), std::string::npos) << log;
  EXPECT_NE(log.find("(task-centric codebook)"), std::string::npos) << log;
  EXPECT_NE(log.find("| feature change (reference) | arm7 | R^2 |"), std::string::npos) << log;
  // Its TI tokens are stage 1's own, so both folders' TI probe rows read the same.
  std::vector<std::string> ti_rows;
  std::istringstream lines(log);
  for (std::string line; std::getline(lines, line);)
    if (line.starts_with("| TI (stage 1) | arm7 |")) ti_rows.push_back(line);
  ASSERT_EQ(ti_rows.size(), 2u) << log;
  EXPECT_EQ(ti_rows[0], ti_rows[1]);
  // The summary puts every model's token sets side by side, references once at the end.
  const size_t summary = log.find("## All models");
  ASSERT_NE(summary, std::string::npos) << log;
  // The hand has no actions, so arm7 is the only column.
  // arm7's gripper command is -1 or +1 at every step: a column of the other dimensions too.
  EXPECT_NE(log.find("| model | tokens | arm7 R^2 | arm7 motion R^2 |\n", summary),
            std::string::npos)
      << log;
  EXPECT_NE(log.find("/probe2f | TC (stage 2) |", summary), std::string::npos) << log;
  EXPECT_NE(log.find("| - | o_t alone (reference) |", summary), std::string::npos) << log;
  // --policy: the decoded actions of each token set's predicted tokens, the direct fit once
  // (all three folders share one backbone), then the tokens' accuracy without it.
  const size_t policy = log.find("## Policy path: held-out score", summary);
  ASSERT_NE(policy, std::string::npos) << log;
  EXPECT_NE(log.find("/probe_genie | genie (all change) |", policy), std::string::npos) << log;
  const size_t direct = log.find("| - | o_t + words (direct) |", policy);
  EXPECT_NE(direct, std::string::npos) << log;
  EXPECT_EQ(log.find("| - | o_t + words (direct) |", direct + 1), std::string::npos) << log;
  const size_t accuracy = log.find("## Policy path: share of token slots", policy);
  ASSERT_NE(accuracy, std::string::npos) << log;
  EXPECT_NE(log.find("/probe2f | TI + TC |", accuracy), std::string::npos) << log;
  // --history: the same rows again, the policy reading the tokens before; no direct row.
  const size_t history = log.find("## Policy path with one step of history", accuracy);
  ASSERT_NE(history, std::string::npos) << log;
  EXPECT_NE(log.find("/probe2f | TC (stage 2) |", history), std::string::npos) << log;
  EXPECT_EQ(log.find("(direct)", history), std::string::npos) << log;
  EXPECT_NE(log.find("## Policy path with history: share of token slots", history),
            std::string::npos)
      << log;
  EXPECT_EQ(Run({"lam", "probe", "--lam", dir_ + "/probe1", "--data", File("arm7"), "--history"}),
            2);
  EXPECT_NE(Slurp(last_log_).find("--history"), std::string::npos) << Slurp(last_log_);

  // lam curves: the stage 2 is drawn after its stage 1's 6 steps, the Genie run from 0.
  const std::string png = dir_ + "/curves.png";
  ASSERT_EQ(Run({"lam", "curves", "--lam", dir_ + "/probe1", dir_ + "/probe_genie",
                 dir_ + "/probe2f", "--out", png}),
            0)
      << Slurp(last_log_);
  const std::string curves = Slurp(last_log_);
  EXPECT_NE(curves.find("/probe_genie | 1 | 6 | "), std::string::npos) << curves;
  EXPECT_NE(curves.find("/probe2f | 2 | 12 (after 6) | "), std::string::npos) << curves;
  EXPECT_GT(std::filesystem::file_size(png), 1000u);
  // A folder without losses.csv is an error naming the file, not a crash.
  std::filesystem::create_directories(dir_ + "/empty_run");
  EXPECT_EQ(Run({"lam", "curves", "--lam", dir_ + "/empty_run", "--out", png}), 1);
  EXPECT_NE(Slurp(last_log_).find("empty_run/losses.csv"), std::string::npos) << Slurp(last_log_);
}

TEST_F(LamToolsTest, BadInputIsAConfigErrorNamingTheKey) {
  EXPECT_EQ(Run(Train("1", "bad", {"--target", "voxels"})), 2);
  EXPECT_NE(Slurp(last_log_).find("--target"), std::string::npos) << Slurp(last_log_);
  EXPECT_NE(Slurp(last_log_).find("voxels"), std::string::npos);
  EXPECT_EQ(Run(Train("1", "bad", {"--ti-encoder", "frozen"})), 2);  // a stage-2 choice
  EXPECT_NE(Slurp(last_log_).find("--ti-encoder"), std::string::npos) << Slurp(last_log_);
  EXPECT_EQ(
      Run(Train("2", "bad", {"--init", "s1", "--tc-init", "fresh", "--ti-encoder", "shared"})),
      2);  // a fresh TC encoder needs the frozen copy beside it
  EXPECT_NE(Slurp(last_log_).find("--tc-init"), std::string::npos) << Slurp(last_log_);
  EXPECT_NE(Slurp(last_log_).find("--tc-init"), std::string::npos) << Slurp(last_log_);
  EXPECT_EQ(Run(Train("2", "bad2", {"--init", dir_ + "/genie_missing"})), 1);
  EXPECT_NE(Slurp(last_log_).find("genie_missing"), std::string::npos) << Slurp(last_log_);
}

}  // namespace
}  // namespace anyact::tools
