// The conformance test every registered robot passes (DESIGN.md section 6), without DDS: for each
// folder of embodiments/ with a spec.yaml, the spec loads; unless the robot is video only, its
// environment runs a short episode, observes the spec's camera and proprio, applies actions of
// the spec's size, holds without moving; and a seeded decoder for the spec returns chunks inside
// the spec's ranges. A new robot folder is tested by adding it, with no line here.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/error.h"
#include "embodiments/robots.h"
#include "embodiments/sdk/embodiment_spec.h"
#include "learning/decoders/latent_decoder.h"
#include "learning/decoders/torch_decoder.h"
#include "learning/policy/model_folder.h"
#include "transport/messages.h"

namespace anyact::embodiments {
namespace {

namespace fs = std::filesystem;
using sdk::EmbodimentKind;
using sdk::EmbodimentSpec;

constexpr int kSettleSteps = 10;  // the arm binding's settle steps count toward max_steps

// A short episode: 5 client steps for arms (after the settle steps), 5 for navigation.
RobotOptions ShortEpisode(const EmbodimentSpec& spec) {
  return {.max_steps = spec.kind == EmbodimentKind::kArm ? kSettleSteps + 5 : 5};
}

// The middle of every dimension's range (a discrete id rounded down; a two-state dimension at
// its low state, as a gripper open or a base that does not stop).
std::vector<float> MidAction(const EmbodimentSpec& spec) {
  std::vector<float> a;
  for (const auto& d : spec.actions) {
    const double mid = d.binary ? d.low : 0.5 * (d.low + d.high);
    a.push_back(static_cast<float>(spec.discrete() ? std::floor(mid) : mid));
  }
  return a;
}

double Distance3(const std::vector<float>& a, const std::vector<float>& b) {
  return std::sqrt(std::pow(a[0] - b[0], 2) + std::pow(a[1] - b[1], 2) + std::pow(a[2] - b[2], 2));
}

// Every registered robot, video-only ones included.
class RobotSpecTest : public ::testing::TestWithParam<std::string> {};

TEST_P(RobotSpecTest, TheSpecLoadsAndIsComplete) {
  EmbodimentSpec spec;
  ASSERT_NO_THROW(spec = sdk::LoadEmbodimentSpec(GetParam())) << GetParam();
  EXPECT_EQ(spec.name, GetParam());
  EXPECT_EQ(spec.id, msg::EmbodimentIdFromName(spec.name));
  EXPECT_GT(spec.action_dim(), 0);
  EXPECT_GT(spec.chunk_size, 0);
  EXPECT_GT(spec.control_rate_hz, 0);
  EXPECT_GT(spec.camera.width, 0);
  EXPECT_GT(spec.camera.height, 0);
  for (const auto& d : spec.actions) EXPECT_LT(d.low, d.high) << d.name;
  // Nothing to run for a video-only robot: the registry says so with a ConfigError.
  if (spec.kind == EmbodimentKind::kVideoOnly) {
    EXPECT_THROW(MakeEnvironment(spec, {}), core::ConfigError);
  }
  if (spec.discrete()) {
    ASSERT_EQ(spec.action_dim(), 1);
    EXPECT_EQ(spec.actions[0].high - spec.actions[0].low + 1,
              static_cast<double>(spec.discrete_actions.size()));
  }
}

// Every registered robot that can be simulated (all but video-only ones).
class RobotConformanceTest : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    ASSERT_NO_THROW(spec_ = sdk::LoadEmbodimentSpec(GetParam())) << GetParam();
    ASSERT_NO_THROW(env_ = MakeEnvironment(spec_, ShortEpisode(spec_))) << GetParam();
    ASSERT_GT(env_->NumTasks(), 0);
    env_->Reset({.task = 0, .trial = 0});
  }
  std::vector<float> Observe() {
    env_->Observe(&obs_);
    return obs_.proprio;
  }

  EmbodimentSpec spec_;
  std::unique_ptr<sim::Environment> env_;
  sim::EnvObservation obs_;
};

TEST_P(RobotConformanceTest, ObserveGivesTheSpecsCameraAndProprio) {
  Observe();
  EXPECT_EQ(obs_.width, spec_.camera.width);
  EXPECT_EQ(obs_.height, spec_.camera.height);
  EXPECT_EQ(obs_.rgb.size(), size_t(spec_.camera.width) * spec_.camera.height * 3);
  EXPECT_EQ(obs_.proprio.size(), static_cast<size_t>(spec_.proprio_dim));
  EXPECT_FALSE(obs_.instruction.empty());
  const auto [lo, hi] = std::minmax_element(obs_.rgb.begin(), obs_.rgb.end());
  EXPECT_GT(*hi - *lo, 20) << "a blank frame";
}

TEST_P(RobotConformanceTest, AShortEpisodeRunsToItsEnd) {
  const std::vector<float> mid = MidAction(spec_);
  int steps = 0;
  while (!env_->Done() && steps < 100) {
    Observe();
    env_->Apply(mid);
    ++steps;
  }
  EXPECT_TRUE(env_->Done());
  EXPECT_EQ(steps, 5);
  EXPECT_EQ(env_->Outcome().steps, 5);
  EXPECT_FALSE(env_->Outcome().task.empty());
  // Done: nothing more runs.
  EXPECT_TRUE(env_->Apply(mid).applied.empty());
}

TEST_P(RobotConformanceTest, ApplyReturnsAnActionOfTheSpecsSizeInRange) {
  if (spec_.discrete()) {
    // Every id, each from a fresh episode (STOP ends one).
    for (int id = int(spec_.actions[0].low); id <= int(spec_.actions[0].high); ++id) {
      env_->Reset({.task = 0, .trial = 0});
      const std::vector<float> a = {static_cast<float>(id)};
      EXPECT_EQ(env_->Apply(a).applied, a) << "id " << id;
    }
    return;
  }
  const std::vector<float> mid = MidAction(spec_);
  EXPECT_EQ(env_->Apply(mid).applied, mid);
  // Beyond the range, what was applied is inside it.
  std::vector<float> far;
  for (const auto& d : spec_.actions) far.push_back(static_cast<float>(d.high + 1));
  const sim::StepResult r = env_->Apply(far);
  ASSERT_EQ(r.applied.size(), static_cast<size_t>(spec_.action_dim()));
  for (int i = 0; i < spec_.action_dim(); ++i) {
    // Actions are float32 (as on the wire): a range like 0.3 is its nearest float.
    EXPECT_GE(r.applied[i], float(spec_.actions[i].low)) << spec_.actions[i].name;
    EXPECT_LE(r.applied[i], float(spec_.actions[i].high)) << spec_.actions[i].name;
  }
}

TEST_P(RobotConformanceTest, HoldDoesNotMoveTheRobot) {
  const std::vector<float> mid = MidAction(spec_);
  if (spec_.discrete()) {
    // MOVE_FORWARD first (an id that moves), then holds: the state stays exactly as it was.
    env_->Apply(std::vector<float>{1});
    const uint64_t before = env_->StateHash();
    for (int i = 0; i < 3; ++i) {
      const sim::StepResult r = env_->Hold();
      EXPECT_TRUE(r.applied.empty() || r.applied.size() == 1u);
      EXPECT_EQ(env_->StateHash(), before) << "hold " << i;
    }
    return;
  }
  if (spec_.kind != EmbodimentKind::kArm) {
    // Any other continuous robot: holds apply an action of the spec's size (or none) and leave
    // the simulator's state exactly as it was.
    env_->Apply(mid);
    const uint64_t before = env_->StateHash();
    for (int i = 0; i < 3; ++i) {
      const sim::StepResult r = env_->Hold();
      EXPECT_TRUE(r.applied.empty() || r.applied.size() == size_t(spec_.action_dim()));
      EXPECT_EQ(env_->StateHash(), before) << "hold " << i;
    }
    return;
  }
  // Arms: the gripper site (proprio 0..2) stays within 1 mm, the gripper command is kept.
  ASSERT_GE(spec_.proprio_dim, 3);
  env_->Apply(mid);
  const std::vector<float> start = Observe();
  for (int i = 0; i < 3; ++i) {
    const sim::StepResult r = env_->Hold();
    ASSERT_EQ(r.applied.size(), static_cast<size_t>(spec_.action_dim()));
    EXPECT_EQ(r.applied.back(), mid.back()) << "the hold must keep the gripper command";
    EXPECT_LT(Distance3(Observe(), start), 1e-3) << "hold " << i;
  }
}

// A models folder with one seeded decoder for the spec (the others' files are placeholders: a
// decoder never reads them).
std::string DecoderFolder(const EmbodimentSpec& spec) {
  const std::string dir = ::testing::TempDir() + "conformance_models_" + spec.name;
  fs::remove_all(dir);
  fs::create_directories(dir + "/decoders");
  learning::policy::ModelManifest m;
  m.dir = dir;
  m.version = "conformance";
  for (const std::string& f : {m.backbone, m.policy, m.words}) std::ofstream(m.Path(f)) << "";
  torch::manual_seed(11);
  learning::decoders::DecoderOptions o;
  o.chunk_size = spec.chunk_size;
  o.action_dim = spec.action_dim();
  o.num_classes = spec.discrete() ? int64_t(spec.discrete_actions.size()) : 0;
  learning::decoders::LatentDecoder decoder(o);
  m.decoders[spec.name] = "decoders/" + spec.name + ".pt";
  learning::decoders::SaveDecoder(decoder, m.Path(m.decoders[spec.name]));
  learning::policy::WriteManifest(m);
  return dir;
}

TEST_P(RobotConformanceTest, TheDecoderReturnsChunksInsideTheSpecsRanges) {
  const std::string models = DecoderFolder(spec_);
  // As a client runs it: the learned head, then the robot's own adapt_chunk.
  auto decoder = BindDecoder(spec_, learning::decoders::LoadTorchDecoder(models, spec_));
  fs::remove_all(models);
  std::mt19937 rng(5);
  std::normal_distribution<float> normal;
  constexpr int kEmbed = 64, kVisual = 16;
  for (int trial = 0; trial < 8; ++trial) {
    // Embeddings of growing scale: large ones saturate the outputs at the range's ends.
    const float scale = 1.0f + 10.0f * trial;
    std::vector<float> actions(sdk::kNumLatentTokens * kEmbed), visual(kVisual * kEmbed);
    for (float& v : actions) v = scale * normal(rng);
    for (float& v : visual) v = scale * normal(rng);
    sdk::LatentReply reply;
    for (auto& t : reply.tokens) t = static_cast<uint8_t>(rng() % msg::kNumCodes);
    reply.embed_dim = kEmbed;
    reply.num_visual = kVisual;
    reply.action_embeddings = actions;
    reply.visual_embeddings = visual;
    const sdk::ActionChunk chunk = decoder->Decode(reply);
    ASSERT_EQ(chunk.chunk_size, spec_.chunk_size);
    ASSERT_EQ(chunk.action_dim, spec_.action_dim());
    ASSERT_EQ(chunk.values.size(), size_t(spec_.chunk_size) * spec_.action_dim());
    for (size_t i = 0; i < chunk.values.size(); ++i) {
      const auto& d = spec_.actions[i % spec_.actions.size()];
      const float v = chunk.values[i];
      EXPECT_GE(v, float(d.low)) << d.name << " at " << i << ", trial " << trial;
      EXPECT_LE(v, float(d.high)) << d.name << " at " << i << ", trial " << trial;
      if (spec_.discrete()) {
        EXPECT_EQ(v, std::round(v)) << "an id must be an integer";
      }
    }
  }
}

// The robots whose spec says they can be simulated; one whose spec does not load is kept, so
// its SetUp fails with the loader's message rather than the binary at start-up.
std::vector<std::string> SimulatedRobots() {
  std::vector<std::string> names;
  for (const std::string& name : sdk::EmbodimentNames()) {
    try {
      if (sdk::LoadEmbodimentSpec(name).kind == EmbodimentKind::kVideoOnly) continue;
    } catch (const std::exception&) {
    }
    names.push_back(name);
  }
  return names;
}

const auto kName = [](const auto& p) { return p.param; };
INSTANTIATE_TEST_SUITE_P(Registered, RobotSpecTest, ::testing::ValuesIn(sdk::EmbodimentNames()),
                         kName);
INSTANTIATE_TEST_SUITE_P(Registered, RobotConformanceTest, ::testing::ValuesIn(SimulatedRobots()),
                         kName);

}  // namespace
}  // namespace anyact::embodiments
