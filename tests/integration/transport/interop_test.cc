// Fast DDS <-> Cyclone DDS interop through anyact's transport, between real processes: the peer
// process writes, this process reads, for all four vendor pairs, each case on its own domain.

#include <signal.h>

#include <set>
#include <thread>

#include <gtest/gtest.h>

#include "core/subprocess.h"
#include "tests/integration/transport/samples.h"
#include "transport/describe.h"
#include "transport/transport.h"

namespace anyact::transport {
namespace {

using namespace std::chrono_literals;
using testing::TestDomain;

struct Pair {
  Vendor writer;
  Vendor reader;
  int index;
};

std::string PairName(const ::testing::TestParamInfo<Pair>& info) {
  auto name = [](Vendor v) { return v == Vendor::kFastDds ? "Fast" : "Cyclone"; };
  return std::string(name(info.param.writer)) + "To" + name(info.param.reader);
}

enum Case : uint32_t { kTypes, kKeys, kBig, kAlive, kStream, kMalformed, kLast };

class InteropTest : public ::testing::TestWithParam<Pair> {
 protected:
  uint32_t Domain(Case c) const { return TestDomain(c * 4 + GetParam().index); }

  std::unique_ptr<Participant> Join(Case c, double loss = 0) {
    ParticipantConfig cfg;
    cfg.vendor = GetParam().reader;
    cfg.domain_id = Domain(c);
    cfg.test_loss = loss;
    cfg.name = "interop-test";
    return Participant::Create(cfg);
  }

  core::Subprocess StartPeer(const std::string& which, Case c, double loss = 0) {
    return core::Subprocess::Start({ANYACT_PEER_PATH, which,
                                    std::string(VendorName(GetParam().writer)),
                                    std::to_string(Domain(c)), std::to_string(loss)});
  }
};

// Takes samples until n arrived or the timeout passed.
template <typename T>
std::vector<T> Collect(Reader<T>& reader, size_t n, core::Duration timeout) {
  std::vector<T> out;
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (out.size() < n && std::chrono::steady_clock::now() < end) {
    if (reader.Wait(50ms)) reader.Take(&out);
  }
  return out;
}

template <typename T>
void ExpectOne(Reader<T>& reader, const T& expected) {
  auto got = Collect(reader, 1, 30s);
  ASSERT_EQ(got.size(), 1u) << "nothing arrived on " << reader.topic();
  EXPECT_TRUE(got[0] == expected) << "got      " << msg::Describe(got[0]) << "\nexpected "
                                  << msg::Describe(expected);
}

TEST_P(InteropTest, EveryTypeRoundTripsFieldExact) {
  auto p = Join(kTypes);
  auto obs = p->CreateReader<msg::Observation>("test/Observation", StreamQos());
  auto la = p->CreateReader<msg::LatentAction>("test/LatentAction", StreamQos());
  auto info = p->CreateReader<msg::EmbodimentInfo>("test/EmbodimentInfo", StreamQos());
  auto status = p->CreateReader<msg::ServerStatus>("test/ServerStatus", StreamQos());
  auto event = p->CreateReader<msg::EpisodeEvent>("test/EpisodeEvent", StreamQos());
  auto chunk = p->CreateReader<msg::ActionChunk>("test/ActionChunk", StreamQos());
  auto ping = p->CreateReader<msg::Ping>("test/Ping", StreamQos());
  auto peer = StartPeer("types", kTypes);
  auto frames = Collect(*obs, 2, 30s);
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_TRUE(frames[0] == testing::SampleObservation(42, 1)) << msg::Describe(frames[0]);
  EXPECT_TRUE(frames[1] == testing::SampleJpegObservation()) << msg::Describe(frames[1]);
  auto las = Collect(*la, 2, 30s);
  ASSERT_EQ(las.size(), 2u);
  EXPECT_TRUE(las[0] == testing::SampleLatentAction(msg::Precision::kFp32));
  EXPECT_TRUE(las[1] == testing::SampleLatentAction(msg::Precision::kFp16));
  ExpectOne(*info, testing::SampleEmbodimentInfo());
  ExpectOne(*status, testing::SampleServerStatus());
  ExpectOne(*event, testing::SampleEpisodeEvent());
  ExpectOne(*chunk, testing::SampleActionChunk());
  ExpectOne(*ping, testing::SamplePing(5, 100));
  EXPECT_EQ(obs->Stats().rejected + la->Stats().rejected, 0u);
}

TEST_P(InteropTest, ThirtyTwoKeyedEmbodimentsAtOnce) {
  auto p = Join(kKeys);
  auto obs = p->CreateReader<msg::Observation>("test/keys", StreamQos());
  auto peer = StartPeer("keys", kKeys);
  auto got = Collect(*obs, 64, 30s);
  ASSERT_EQ(got.size(), 64u);
  std::set<std::pair<uint32_t, uint32_t>> seen;
  for (const auto& m : got) {
    EXPECT_TRUE(m == testing::SampleObservation(m.embodiment_id, m.step)) << msg::Describe(m);
    seen.insert({m.embodiment_id, m.step});
  }
  EXPECT_EQ(seen.size(), 64u);  // 32 embodiments x 2 steps, none lost to instance limits
}

TEST_P(InteropTest, SamplesOfHundredsOfKilobytes) {
  auto p = Join(kBig);
  auto ping = p->CreateReader<msg::Ping>("test/big", StreamQos());
  auto obs = p->CreateReader<msg::Observation>("test/big_obs", StreamQos());
  auto peer = StartPeer("big", kBig);
  auto pings = Collect(*ping, 3, 30s);
  ASSERT_EQ(pings.size(), 3u);
  for (uint64_t i = 0; i < 3; ++i) EXPECT_TRUE(pings[i] == testing::SamplePing(i, 300'000));
  auto frames = Collect(*obs, 1, 30s);
  ASSERT_EQ(frames.size(), 1u) << "rejected " << obs->Stats().rejected;
  ASSERT_EQ(frames[0].image.size(), 512u * 512 * 3);
  for (size_t i = 0; i < frames[0].image.size(); i += 4099) {
    ASSERT_EQ(frames[0].image[i], static_cast<uint8_t>(i % 251)) << "byte " << i;
  }
}

// The event only: how soon it is seen is measured by `anyact bench liveliness`, not asserted here.
TEST_P(InteropTest, KilledWriterIsSeenNotAlive) {
  auto p = Join(kAlive);
  auto ping = p->CreateReader<msg::Ping>("test/alive", StreamQos());
  auto peer = StartPeer("alive", kAlive);
  ASSERT_EQ(Collect(*ping, 1, 30s).size(), 1u);
  const auto wait_alive = std::chrono::steady_clock::now() + 10s;
  while (ping->Stats().alive_writers != 1 && std::chrono::steady_clock::now() < wait_alive) {
    std::this_thread::sleep_for(5ms);
  }
  ASSERT_EQ(ping->Stats().alive_writers, 1);
  ASSERT_TRUE(peer.Running());
  peer.Signal(SIGKILL);
  // A guard against a hang, many leases long: the promise is that the loss is seen at all.
  const auto guard = std::chrono::steady_clock::now() + 20s;
  while (ping->Stats().alive_writers != 0 && std::chrono::steady_clock::now() < guard) {
    std::this_thread::sleep_for(5ms);
  }
  EXPECT_EQ(ping->Stats().alive_writers, 0) << "a killed writer is still counted alive";
}

TEST_P(InteropTest, ReliableKeepAllStreamSurvivesTwentyPercentLoss) {
  constexpr double kLoss = 0.2;
  auto p = Join(kStream, kLoss);
  auto ping = p->CreateReader<msg::Ping>("test/stream", StreamQos());
  auto go = p->CreateWriter<msg::Ping>("test/stream_go", StatusQos());
  auto peer = StartPeer("stream", kStream, kLoss);
  // The stream starts once this side matched the writer too (see the peer's Stream).
  const auto matched_by = std::chrono::steady_clock::now() + 60s;
  while (ping->Stats().matched_writers < 1 && std::chrono::steady_clock::now() < matched_by) {
    std::this_thread::sleep_for(5ms);
  }
  ASSERT_EQ(ping->Stats().matched_writers, 1);
  ASSERT_TRUE(go->Write(testing::SamplePing(0, 8)).ok());
  auto got = Collect(*ping, 1000, 150s);
  ASSERT_EQ(got.size(), 1000u) << "peer running: " << peer.Running() << ", alive writers "
                               << ping->Stats().alive_writers << ", matched "
                               << ping->Stats().matched_writers;
  for (uint64_t i = 0; i < got.size(); ++i) {
    ASSERT_EQ(got[i].seq, i) << "out of order at " << i;
    ASSERT_TRUE(got[i] == testing::SamplePing(i, 1024)) << "payload differs at " << i;
  }
}

// A writer that waited for the acknowledgments before it exited has delivered everything, though
// 30% of the datagrams were lost both ways and it left at once (a robot's last EpisodeEvents).
TEST_P(InteropTest, ABurstAcknowledgedBeforeTheWriterExitsArrivesWhole) {
  constexpr double kLoss = 0.3;
  auto p = Join(kLast, kLoss);
  auto events = p->CreateReader<msg::Ping>("test/last", StreamQos());
  auto go = p->CreateWriter<msg::Ping>("test/last_go", StatusQos());
  auto peer = StartPeer("last", kLast, kLoss);
  const auto matched_by = std::chrono::steady_clock::now() + 60s;
  while (events->Stats().matched_writers < 1 && std::chrono::steady_clock::now() < matched_by) {
    std::this_thread::sleep_for(5ms);
  }
  ASSERT_EQ(events->Stats().matched_writers, 1);
  ASSERT_TRUE(go->Write(testing::SamplePing(0, 8)).ok());
  ASSERT_EQ(peer.Wait(90s), 0) << "the writer's acknowledgments";
  auto got = Collect(*events, 40, 5s);
  ASSERT_EQ(got.size(), 40u) << "samples lost with the writer";
  for (uint64_t i = 0; i < got.size(); ++i) EXPECT_EQ(got[i].seq, i);
}

TEST_P(InteropTest, MalformedSamplesAreRejectedCountedAndSurvived) {
  auto p = Join(kMalformed);
  auto obs = p->CreateReader<msg::Observation>("test/malformed_obs", StreamQos());
  auto la = p->CreateReader<msg::LatentAction>("test/malformed_la", StreamQos());
  auto peer = StartPeer("malformed", kMalformed);
  // Only the valid sample that follows the bad ones is delivered on each topic.
  ExpectOne(*la, testing::SampleLatentAction(msg::Precision::kFp32));
  ExpectOne(*obs, testing::SampleObservation(3, 2));
  EXPECT_EQ(la->Stats().rejected, 2u);   // NaN embedding, token 17
  EXPECT_EQ(obs->Stats().rejected, 2u);  // embodiment_id 0, image shorter than its header
  EXPECT_EQ(la->Stats().received, 1u);
  EXPECT_EQ(obs->Stats().received, 1u);
}

INSTANTIATE_TEST_SUITE_P(Pairs, InteropTest,
                         ::testing::Values(Pair{Vendor::kFastDds, Vendor::kFastDds, 0},
                                           Pair{Vendor::kCycloneDds, Vendor::kCycloneDds, 1},
                                           Pair{Vendor::kFastDds, Vendor::kCycloneDds, 2},
                                           Pair{Vendor::kCycloneDds, Vendor::kFastDds, 3}),
                         PairName);

}  // namespace
}  // namespace anyact::transport
