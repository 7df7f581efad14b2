// Every verb refuses a bad count, size, rate, domain or output path before any work: exit code 2
// and a message naming the option, never a library's message after the work, and nothing
// written. One row per option, run as a newcomer would type it.

#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/support/anyact_runs.h"

namespace anyact::tools {
namespace {

using testing::ReadFile;
using testing::RunAnyact;

struct BadOption {
  std::string option;  // what the message must name
  std::vector<std::string> args;
};

std::string Models() { return std::string(ANYACT_SOURCE_DIR) + "/models/default"; }
std::string Lam() { return Models() + "/lam"; }
// Any file that exists: the verbs' file checks pass, so the option under test is what is refused.
std::string AFile() { return Models() + "/manifest.yaml"; }
std::string Out(const std::string& name) { return ::testing::TempDir() + "bad_options/" + name; }

std::vector<BadOption> Table() {
  const std::string m = Models(), lam = Lam(), f = AFile();
  return {
      {"--count", {"echo", "anyact/Observation", "--type", "Observation", "--count", "-3"}},
      {"--timeout", {"echo", "anyact/Observation", "--type", "Observation", "--timeout", "-1"}},
      {"--domain", {"echo", "anyact/Observation", "--type", "Observation", "--domain", "300"}},
      {"--samples", {"bench", "transport", "--samples", "0"}},
      {"--warmup", {"bench", "transport", "--warmup", "-1"}},
      {"--payloads", {"bench", "transport", "--payloads", "0"}},
      {"--domain", {"bench", "transport", "--domain", "225"}},
      {"--dds", {"bench", "transport", "--dds", "zenoh"}},
      {"--dds", {"serve", "--models", Models(), "--dds", "zenoh"}},
      {"--discovery", {"serve", "--models", Models(), "--discovery", "wifi"}},
      {"--robots", {"bench", "e2e", "--robots", "0"}},
      {"--threads", {"bench", "e2e", "--threads", "0"}},
      {"--kills", {"bench", "liveliness", "--kills", "0"}},
      {"--domain", {"bench", "liveliness", "--domain", "227"}},
      {"--size", {"sim", "nav", "--size", "-4", "--render", Out("nav.png")}},
      {"--render", {"sim", "nav", "--render", Out("nav.gif")}},
      {"--episode", {"sim", "nav", "--episode", "99999999", "--render", Out("nav.png")}},
      {"--task", {"sim", "arm", "--task", "42", "--render", Out("arm.png")}},
      {"--size", {"sim", "arm", "--size", "0", "--render", Out("arm.png")}},
      {"--render", {"sim", "arm", "--render", Out("arm.bmp")}},
      {"--demos", {"datagen", "nav", "--demos", "-4", "--out", Out("nav.h5")}},
      {"--demos", {"datagen", "nav", "--limit", "-4", "--out", Out("nav.h5")}},  // older name
      {"--size", {"datagen", "nav", "--size", "0", "--out", Out("nav.h5")}},
      {"--scale", {"datagen", "nav-episodes", "--scale", "0", "--out", Out("r2r")}},
      {"--out", {"datagen", "nav-episodes", "--out", "/proc/anyact/r2r"}},
      {"--task", {"datagen", "arm", "--task", "11", "--out", Out("arm.h5")}},
      {"--demos", {"datagen", "arm", "--demos", "0", "--out", Out("arm.h5")}},
      {"--workers", {"datagen", "arm", "--workers", "0", "--out", Out("arm.h5")}},
      {"--out", {"datagen", "arm", "--demos", "1", "--task", "0", "--out", "/proc/anyact/a.h5"}},
      {"--demos",
       {"datagen", "robot", "--embodiment", "diff_drive", "--demos", "0", "--out", Out("dd.h5")}},
      {"--trials", {"eval", "nav", "--trials", "-4"}},
      {"--inits", {"eval", "arm-expert", "--inits", "0"}},
      {"--workers", {"eval", "arm-expert", "--workers", "0"}},
      {"--trials",
       {"eval", "offline", "--models", m, "--embodiment", "arm7", "--suite", "spatial", "--trials",
        "0"}},
      {"--tasks",
       {"eval", "offline", "--models", m, "--embodiment", "arm7", "--suite", "spatial", "--tasks",
        "-1"}},
      {"--temperature",
       {"eval", "offline", "--models", m, "--embodiment", "arm7", "--suite", "spatial",
        "--temperature", "-1"}},
      {"--top-p",
       {"eval", "offline", "--models", m, "--embodiment", "arm7", "--suite", "spatial", "--top-p",
        "1.5"}},
      {"--nav-scale",
       {"eval", "offline", "--models", m, "--embodiment", "planar_nav", "--nav", "val_unseen",
        "--nav-scale", "-2"}},
      {"--demos",
       {"eval", "open-loop", "--models", m, "--embodiment", "arm7", "--data", f, "--demos", "0"}},
      {"--trials",
       {"eval", "live", "--models", m, "--embodiments", "arm7", "--suite", "spatial", "--trials",
        "0", "--run-dir", Out("live")}},
      {"--timeout",
       {"eval", "live", "--models", m, "--embodiments", "arm7", "--suite", "spatial", "--timeout",
        "-1", "--run-dir", Out("live")}},
      {"--steps",
       {"train", "lam", "--stage", "1", "--data", f, "--out", Out("lam"), "--steps", "0"}},
      {"--stage", {"train", "lam", "--stage", "3", "--data", f, "--out", Out("lam")}},
      {"--codes",
       {"train", "lam", "--stage", "1", "--data", f, "--out", Out("lam"), "--codes", "0"}},
      {"--lr", {"train", "policy", "--data", f, "--lam", lam, "--out", Out("p"), "--lr", "0"}},
      {"--history-share",
       {"train", "policy", "--data", f, "--lam", lam, "--out", Out("p"), "--history-share", "2"}},
      {"--fraction",
       {"train", "decoder", "--embodiment", "arm7", "--data", f, "--models", m, "--fraction", "0"}},
      {"--batch",
       {"train", "bc", "--embodiment", "arm7", "--data", f, "--out", Out("bc"), "--batch", "-1"}},
      {"--batch", {"label", "--lam", lam, "--data", f, "--batch", "0"}},
      {"--threads", {"features", "--lam", lam, "--data", f, "--threads", "0"}},
      {"--rows",
       {"lam", "inspect", "--lam", lam, "--data", f, "--out", Out("i.png"), "--rows", "0"}},
      {"--folds", {"lam", "probe", "--lam", lam, "--data", f, "--folds", "0"}},
      {"--tail", {"lam", "curves", "--lam", lam, "--out", Out("c.png"), "--tail", "2"}},
      {"--max-batch", {"serve", "--models", m, "--max-batch", "0"}},
      {"--top-p", {"serve", "--models", m, "--top-p", "1.5"}},
      {"--domain", {"serve", "--models", m, "--domain", "230"}},
      {"--deadline-ms",
       {"client", "--models", m, "--embodiment", "arm7", "--suite", "spatial", "--deadline-ms",
        "0"}},
      {"--timings",
       {"client", "--models", m, "--embodiment", "arm7", "--suite", "spatial", "--timings",
        Out("t.txt")}},
      {"--video",
       {"client", "--models", m, "--embodiment", "arm7", "--suite", "spatial", "--video",
        "/proc/anyact"}},
      {"--timeout",
       {"launch", std::string(ANYACT_SOURCE_DIR) + "/launch/demo.yaml", "--timeout", "-1"}},
      {"--duration", {"top", "--duration", "-1"}},
  };
}

TEST(BadOptionsTest, EveryVerbRefusesABadValueBeforeWorkNamingTheOption) {
  const std::string log = ::testing::TempDir() + "bad_options.txt";
  int rows = 0;
  for (const BadOption& row : Table()) {
    std::filesystem::remove_all(Out(""));
    std::string cmd;
    for (const std::string& a : row.args) cmd += a + " ";
    const int code = RunAnyact(row.args, log);
    const std::string text = ReadFile(log);
    EXPECT_EQ(code, 2) << cmd << "\n" << text;
    EXPECT_NE(text.find(row.option), std::string::npos) << cmd << "\n" << text;
    for (const char* raw : {"OpenCV", "map::at", "terminate called", "HDF5-DIAG"}) {
      EXPECT_EQ(text.find(raw), std::string::npos) << cmd << " shows a library's message\n" << text;
    }
    // Nothing made: the output folder of the row stays empty (or absent).
    EXPECT_TRUE(!std::filesystem::exists(Out("")) || std::filesystem::is_empty(Out("")))
        << cmd << " wrote something before refusing";
    ++rows;
  }
  EXPECT_EQ(rows, static_cast<int>(Table().size()));
}

}  // namespace
}  // namespace anyact::tools
