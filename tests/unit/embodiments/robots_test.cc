// The robot registry: bindings registered by name (one anyact_robot line each), the decoder a
// client runs with the robot's adapt_chunk applied, and the refusal of a robot with no binding.
#include "embodiments/robots.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "core/error.h"

namespace anyact::embodiments {
namespace {

namespace fs = std::filesystem;

// Unit-test double of a learned head: one fixed chunk.
class FixedDecoder : public sdk::Decoder {
 public:
  explicit FixedDecoder(sdk::ActionChunk chunk) : chunk_(std::move(chunk)) {}
  sdk::ActionChunk Decode(const sdk::LatentReply&) override { return chunk_; }
  std::string version() const override { return "fixed"; }

 private:
  sdk::ActionChunk chunk_;
};

// Among others: a user's own robot (docs/adding-a-robot.md) registers beside them.
TEST(RobotsTest, TheTemplateAndTheDiffDriveAreRegistered) {
  const std::vector<std::string> robots = RegisteredRobots();
  EXPECT_TRUE(std::is_sorted(robots.begin(), robots.end()));
  for (const char* name : {"diff_drive", "template"})
    EXPECT_NE(std::find(robots.begin(), robots.end(), name), robots.end()) << name;
}

TEST(RobotsTest, TheDiffDrivesChunksObeyItsWheelLimit) {
  const sdk::EmbodimentSpec spec = sdk::LoadEmbodimentSpec("diff_drive");
  // Full speed and full turn need 0.6 + 1.5 x 0.15 m/s of a wheel: scaled to 0.6 together.
  auto decoder = BindDecoder(
      spec,
      std::make_unique<FixedDecoder>(sdk::ActionChunk{
          .chunk_size = 2, .action_dim = 3, .values = {0.6f, 1.5f, 0.0f, 0.2f, -0.5f, 0.0f}}));
  const sdk::ActionChunk c = decoder->Decode({});
  const float scale = 0.6f / (0.6f + 1.5f * 0.15f);
  EXPECT_NEAR(c.values[0], 0.6f * scale, 1e-6);
  EXPECT_NEAR(c.values[1], 1.5f * scale, 1e-6);
  EXPECT_NEAR(std::abs(c.values[0]) + std::abs(c.values[1]) * 0.15f, 0.6f, 1e-6);
  // Within the limit: as decoded.
  EXPECT_EQ(c.values[3], 0.2f);
  EXPECT_EQ(c.values[4], -0.5f);
  // The environment executes the same limit.
  auto env = MakeEnvironment(spec, {.suite = "val_unseen"});
  env->Reset({.task = 0});
  const sim::StepResult r = env->Apply(std::vector<float>{0.6f, 1.5f, 0.0f});
  ASSERT_EQ(r.applied.size(), 3u);
  EXPECT_NEAR(r.applied[0], 0.6f * scale, 1e-6);
  EXPECT_NEAR(r.applied[1], 1.5f * scale, 1e-6);
}

TEST(RobotsTest, ARobotWithoutABindingIsLeftAsDecoded) {
  const sdk::EmbodimentSpec spec = sdk::LoadEmbodimentSpec("arm7");
  const std::vector<float> values(size_t(spec.chunk_size) * spec.action_dim(), 5.0f);
  auto decoder = BindDecoder(spec, std::make_unique<FixedDecoder>(sdk::ActionChunk{
                                       spec.chunk_size, spec.action_dim(), values}));
  EXPECT_EQ(decoder->Decode({}).values, values);
}

TEST(RobotsTest, KindOtherWithoutABindingNamesTheLineToAdd) {
  sdk::EmbodimentSpec spec = sdk::LoadEmbodimentSpec("template");
  spec.name = "unbound";
  try {
    MakeEnvironment(spec, {});
    FAIL() << "no binding, no environment";
  } catch (const core::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("anyact_robot(unbound)"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace anyact::embodiments
