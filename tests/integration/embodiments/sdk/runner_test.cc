// The runner with a real participant and no server: an observation that can never be sent (its
// instruction is past the wire's bound) ends its episode as an error, reported once, instead of
// holding forever and warning at every resend. The environment and decoder are doubles: what is
// under test is the runner around them.

#include "embodiments/sdk/runner.h"

#include <atomic>
#include <chrono>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "tests/integration/transport/samples.h"
#include "transport/transport.h"

namespace anyact::embodiments::sdk {
namespace {

using namespace std::chrono_literals;

class LongInstructionEnv : public sim::Environment {
 public:
  explicit LongInstructionEnv(const EmbodimentSpec& spec) : spec_(spec) {}
  int NumTasks() const override { return 2; }
  void Reset(const sim::EpisodeSpec&) override { steps_ = 0; }
  void Observe(sim::EnvObservation* out) override {
    out->width = spec_.camera.width;
    out->height = spec_.camera.height;
    out->rgb.assign(size_t(out->width) * out->height * 3, 90);
    out->proprio.assign(spec_.proprio_dim, 0.f);
    out->instruction.assign(600, 'w');
  }
  sim::StepResult Apply(std::span<const float> a) override {
    ++steps_;
    return {{a.begin(), a.end()}, Done()};
  }
  sim::StepResult Hold() override { return Apply({}); }
  bool Done() const override { return steps_ >= 50; }
  sim::EpisodeOutcome Outcome() const override { return {.steps = steps_, .task = "long"}; }
  uint64_t StateHash() const override { return uint64_t(steps_); }

 private:
  EmbodimentSpec spec_;
  int steps_ = 0;
};

class NeverCalledDecoder : public Decoder {
 public:
  ActionChunk Decode(const LatentReply&) override {
    ADD_FAILURE() << "no reply can come: nothing was sent";
    return {};
  }
  std::string version() const override { return "none"; }
};

TEST(RunnerTest, AnObservationThatCannotBeSentEndsItsEpisodeAsAnErrorReportedOnce) {
  const EmbodimentSpec spec = LoadEmbodimentSpec("arm7");
  transport::ParticipantConfig cfg;
  cfg.vendor = transport::Vendor::kCycloneDds;
  cfg.domain_id = testing::TestDomain(64);
  cfg.name = "runner-test";
  auto participant = transport::Participant::Create(cfg);
  LongInstructionEnv env(spec);
  NeverCalledDecoder decoder;
  for (ClockMode clock : {ClockMode::kSim, ClockMode::kWall}) {
    Runner runner(participant.get(), spec, &env, &decoder,
                  {.clock = clock, .suite = "spatial", .server_wait_ns = 0});
    // A runner that holds instead stops after 20 s here, and the checks below fail.
    std::atomic<bool> stop{false}, finished{false};
    std::thread guard([&] {
      for (int i = 0; i < 200 && !finished; ++i) std::this_thread::sleep_for(100ms);
      stop = true;
    });
    ::testing::internal::CaptureStderr();
    const std::vector<EpisodeReport> done = runner.Run({{0, 0}, {1, 0}}, stop);
    finished = true;
    guard.join();
    const std::string log = ::testing::internal::GetCapturedStderr();
    ASSERT_EQ(done.size(), 2u) << log;
    for (const EpisodeReport& r : done) {
      EXPECT_NE(r.error.find("instruction has 600 characters, at most 511 allowed"),
                std::string::npos)
          << r.error;
      EXPECT_FALSE(r.complete);
      EXPECT_EQ(r.outcome.steps, 0);  // nothing was executed, not even a hold
    }
    // One warning and one error line per episode, not one per resend.
    size_t warnings = 0;
    for (size_t at = 0; (at = log.find("cannot send step", at)) != std::string::npos; ++at)
      ++warnings;
    EXPECT_EQ(warnings, 2u) << log;
    EXPECT_NE(log.find("its observation cannot be sent"), std::string::npos) << log;
  }
}

}  // namespace
}  // namespace anyact::embodiments::sdk
