// The writing side of the transport interop tests, as its own process:
//   transport_peer CASE VENDOR DOMAIN [LOSS [DISCOVERY]]
// It writes the case's samples once a reader has matched, then stays alive until killed.

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>

#include "core/log.h"
#include "tests/integration/transport/samples.h"
#include "transport/transport.h"

using namespace anyact;
using namespace anyact::transport;

namespace {

constexpr auto kMatchTimeout = std::chrono::seconds(60);

template <typename T>
std::unique_ptr<Writer<T>> Open(Participant& p, const std::string& topic, WriterOptions o = {}) {
  auto w = p.CreateWriter<T>(topic, StreamQos(), o);
  if (!w->WaitForReaders(1, kMatchTimeout)) {
    std::fprintf(stderr, "peer: no reader matched on %s\n", topic.c_str());
    std::exit(3);
  }
  return w;
}

// Until the reader says on `topic` that it matched this side's writer (exits 3 otherwise).
void WaitForGo(Participant& p, const std::string& topic) {
  auto go = p.CreateReader<msg::Ping>(topic, StatusQos());
  const auto end = std::chrono::steady_clock::now() + kMatchTimeout;
  std::vector<msg::Ping> said;
  while (said.empty() && std::chrono::steady_clock::now() < end) {
    if (go->Wait(std::chrono::milliseconds(50))) go->Take(&said);
  }
  if (said.empty()) {
    std::fprintf(stderr, "peer: the reader never said it matched\n");
    std::exit(3);
  }
}

template <typename T>
void Put(Writer<T>& w, const T& m) {
  if (core::Status s = w.Write(m); !s.ok()) {
    std::fprintf(stderr, "peer: write failed: %s\n", s.message().c_str());
    std::exit(4);
  }
}

void Types(Participant& p) {
  auto obs = Open<msg::Observation>(p, "test/Observation");
  auto la = Open<msg::LatentAction>(p, "test/LatentAction");
  auto info = Open<msg::EmbodimentInfo>(p, "test/EmbodimentInfo");
  auto status = Open<msg::ServerStatus>(p, "test/ServerStatus");
  auto event = Open<msg::EpisodeEvent>(p, "test/EpisodeEvent");
  auto chunk = Open<msg::ActionChunk>(p, "test/ActionChunk");
  auto ping = Open<msg::Ping>(p, "test/Ping");
  Put(*obs, testing::SampleObservation(42, 1));
  Put(*obs, testing::SampleJpegObservation());
  Put(*la, testing::SampleLatentAction(msg::Precision::kFp32));
  Put(*la, testing::SampleLatentAction(msg::Precision::kFp16));
  Put(*info, testing::SampleEmbodimentInfo());
  Put(*status, testing::SampleServerStatus());
  Put(*event, testing::SampleEpisodeEvent());
  Put(*chunk, testing::SampleActionChunk());
  Put(*ping, testing::SamplePing(5, 100));
  std::this_thread::sleep_for(std::chrono::hours(1));
}

void Keys(Participant& p) {
  auto obs = Open<msg::Observation>(p, "test/keys");
  for (uint32_t step = 0; step < 2; ++step) {
    for (uint32_t e = 1; e <= 32; ++e) Put(*obs, testing::SampleObservation(e, step));
  }
  std::this_thread::sleep_for(std::chrono::hours(1));
}

void Big(Participant& p) {
  auto ping = Open<msg::Ping>(p, "test/big");
  auto obs = Open<msg::Observation>(p, "test/big_obs");
  for (uint64_t i = 0; i < 3; ++i) Put(*ping, testing::SamplePing(i, 300'000));
  msg::Observation m = testing::SampleObservation(7, 0);
  m.image_width = m.image_height = 512;
  m.image.assign(512 * 512 * 3, 0);
  for (size_t i = 0; i < m.image.size(); ++i) m.image[i] = static_cast<uint8_t>(i % 251);
  Put(*obs, m);
  std::this_thread::sleep_for(std::chrono::hours(1));
}

// A volatile reader that matches the writer after the first samples went out starts at the next
// one (Cyclone's rule), and 20% loss delays discovery one way more than the other. So the stream
// starts when the reader says it matched, on a transient-local topic that a late reader still gets.
void Stream(Participant& p) {
  auto ping = Open<msg::Ping>(p, "test/stream");
  WaitForGo(p, "test/stream_go");
  for (uint64_t i = 0; i < 1000; ++i) {
    // A full KEEP_ALL history blocks a write for max_blocking (5 s) and then refuses it: flow
    // control, not loss. On a loaded machine with 20% loss the acks can lag that long, so the
    // same sample is offered again (order is kept), as an application would.
    const msg::Ping sample = testing::SamplePing(i, 1024);
    core::Status s = ping->Write(sample);
    for (int attempt = 0; !s.ok() && attempt < 12; ++attempt) s = ping->Write(sample);
    if (!s.ok()) {
      std::fprintf(stderr, "peer: write failed 13 times: %s\n", s.message().c_str());
      std::exit(4);
    }
  }
  std::this_thread::sleep_for(std::chrono::hours(1));
}

// A robot's last events before it exits: a burst on a reliable topic once the reader said it
// matched, then the wait for every reader's acknowledgment, then the process ends at once.
void Last(Participant& p) {
  auto events = Open<msg::Ping>(p, "test/last");
  WaitForGo(p, "test/last_go");
  for (uint64_t i = 0; i < 40; ++i) Put(*events, testing::SamplePing(i, 256));
  if (!events->WaitForAcknowledgments(std::chrono::seconds(60))) {
    std::fprintf(stderr, "peer: not acknowledged within 60 s\n");
    std::exit(5);
  }
  std::exit(0);  // no destructors, no linger: the process is gone
}

void Alive(Participant& p) {
  auto ping = Open<msg::Ping>(p, "test/alive");
  Put(*ping, testing::SamplePing(1, 10));
  std::this_thread::sleep_for(std::chrono::hours(1));
}

// A status sample on the standard topic; transient-local, so a reader that comes later gets it.
void Announce(Participant& p) {
  auto info = p.CreateWriter<msg::EmbodimentInfo>(kEmbodimentInfoTopic, StatusQos());
  Put(*info, testing::SampleEmbodimentInfo());
  std::this_thread::sleep_for(std::chrono::hours(1));
}

// Bypasses validation to put bad samples on the wire; the receiver must reject each one.
void Malformed(Participant& p) {
  WriterOptions unchecked;
  unchecked.validate = false;
  auto obs = Open<msg::Observation>(p, "test/malformed_obs", unchecked);
  auto la = Open<msg::LatentAction>(p, "test/malformed_la", unchecked);
  msg::LatentAction nan = testing::SampleLatentAction(msg::Precision::kFp32);
  nan.visual_embeddings[5] = std::nanf("");
  Put(*la, nan);
  msg::LatentAction token = testing::SampleLatentAction(msg::Precision::kFp32);
  token.tokens[2] = 17;
  Put(*la, token);
  msg::Observation empty_id = testing::SampleObservation(0, 1);
  Put(*obs, empty_id);
  msg::Observation short_image = testing::SampleObservation(3, 1);
  short_image.image.resize(100);
  Put(*obs, short_image);
  // Then good ones: the receiver must still be running and take them.
  Put(*la, testing::SampleLatentAction(msg::Precision::kFp32));
  Put(*obs, testing::SampleObservation(3, 2));
  std::this_thread::sleep_for(std::chrono::hours(1));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: transport_peer CASE VENDOR DOMAIN [LOSS [DISCOVERY]]\n");
    return 2;
  }
  core::InitLogging("peer", "warn");
  ParticipantConfig c;
  c.vendor = ParseVendor(argv[2]);
  c.domain_id = static_cast<uint32_t>(std::atoi(argv[3]));
  c.test_loss = argc > 4 ? std::atof(argv[4]) : 0.0;
  if (argc > 5) c.discovery = ParseDiscovery(argv[5]);
  c.name = std::string("peer-") + argv[1];
  auto participant = Participant::Create(c);
  const std::string which = argv[1];
  if (which == "types")
    Types(*participant);
  else if (which == "keys")
    Keys(*participant);
  else if (which == "big")
    Big(*participant);
  else if (which == "stream")
    Stream(*participant);
  else if (which == "alive")
    Alive(*participant);
  else if (which == "last")
    Last(*participant);
  else if (which == "malformed")
    Malformed(*participant);
  else if (which == "announce")
    Announce(*participant);
  else {
    std::fprintf(stderr, "peer: unknown case %s\n", which.c_str());
    return 2;
  }
  return 0;
}
