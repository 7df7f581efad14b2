#include "tests/integration/transport/samples.h"

#include <cstdlib>
#include <string>

#include "core/error.h"
#include "transport/participant_config.h"

namespace anyact::testing {

msg::Observation SampleObservation(uint32_t embodiment_id, uint32_t step) {
  msg::Observation m;
  m.embodiment_id = embodiment_id;
  m.episode_id = 0x1234567890ull;
  m.step = step;
  m.request_id = 1000 + step;
  m.stamp_ns = 1'700'000'000'123'456'789;
  m.instruction = "put the black bowl on the plate";
  m.image_width = 16;
  m.image_height = 8;
  m.image_channels = 3;
  m.image.resize(16 * 8 * 3);
  for (size_t i = 0; i < m.image.size(); ++i) m.image[i] = static_cast<uint8_t>(i * 7 + step);
  m.proprio = {0.1f, -0.2f, 0.3f, 1e-7f, -1e7f, 0.0f, 3.25f};
  m.has_history = true;
  m.history_tokens = {1, 15, 0, 7};
  return m;
}

msg::Observation SampleJpegObservation() {
  msg::Observation m = SampleObservation(43, 2);
  m.image_encoding = msg::ImageEncoding::kJpeg;  // not the enum's zero, so a lost field shows
  // SOI, a baseline frame header (8 bit, 8 rows, 16 columns, one component), EOI: the header the
  // validator reads, not a decodable picture (the transport never decodes).
  m.image = {0xff, 0xd8, 0xff, 0xc0, 0, 11, 8, 0, 8, 0, 16, 1, 1, 0x11, 0, 0xff, 0xd9};
  m.has_history = false;
  return m;
}

msg::LatentAction SampleLatentAction(msg::Precision precision) {
  msg::LatentAction m;
  m.embodiment_id = 42;
  m.episode_id = 7;
  m.step = 3;
  m.request_id = 99;
  m.tokens = {3, 1, 4, 15};
  m.embed_dim = 8;
  m.num_visual = 16;
  m.precision = precision;
  // Multiples of 1/8 in a small range are exact in fp16 too, so the round trip is exact.
  for (int i = 0; i < 4 * 8; ++i) m.action_embeddings.push_back((i - 16) * 0.125f);
  for (int i = 0; i < 16 * 8; ++i) m.visual_embeddings.push_back((i % 37 - 18) * 0.25f);
  m.model_version = "policy-test-v1";
  m.server_stamp_ns = 123456789;
  m.queue_us = 250;
  m.model_us = 1750;
  return m;
}

msg::EmbodimentInfo SampleEmbodimentInfo() {
  msg::EmbodimentInfo m;
  m.name = "planar_nav";
  m.embodiment_id = msg::EmbodimentIdFromName(m.name);
  m.kind = msg::EmbodimentKind::kNavigation;  // not the enum's zero, so a lost field shows
  m.action_dim = 4;
  m.chunk_size = 4;
  m.control_rate_hz = 5.0f;
  m.camera = "egocentric";
  m.image_width = 128;
  m.image_height = 128;
  m.decoder_version = "decoder-test-v2";
  m.stamp_ns = 55;
  return m;
}

msg::ServerStatus SampleServerStatus() {
  msg::ServerStatus m;
  m.server_id = 5;
  m.model_version = "policy-test-v1";
  m.state = msg::ServerState::kServing;
  m.queue_depth = 3;
  m.requests_served = 1'000'000'000'000ull;
  m.requests_rejected = 17;
  m.batches = 4242;
  m.mean_batch_size = 2.5f;
  m.latency_p50_ms = 12.25f;
  m.latency_p99_ms = 40.5f;
  m.stamp_ns = -1;
  return m;
}

msg::EpisodeEvent SampleEpisodeEvent() {
  msg::EpisodeEvent m;
  m.embodiment_id = 9;
  m.episode_id = 77;
  m.event = msg::EpisodeEventKind::kEnd;
  m.suite = "libero_goal";
  m.task = "open_the_middle_drawer";
  m.trial = 49;
  m.success = true;
  m.steps = 187;
  m.metrics = {{"ne", 1.5f}, {"spl", 0.875f}, {"ndtw", 0.5f}};
  m.stamp_ns = 31337;
  return m;
}

msg::ActionChunk SampleActionChunk() {
  msg::ActionChunk m;
  m.embodiment_id = 9;
  m.episode_id = 77;
  m.step = 5;
  m.request_id = 123;
  m.action_dim = 7;
  m.chunk_size = 12;
  for (int i = 0; i < 7 * 12; ++i) m.actions.push_back(static_cast<float>(i) / 84.0f - 0.5f);
  m.stamp_ns = 8;
  return m;
}

msg::Ping SamplePing(uint64_t seq, size_t payload_bytes) {
  msg::Ping m;
  m.sender_id = 77;
  m.seq = seq;
  m.stamp_ns = static_cast<int64_t>(seq) * 1000;
  m.payload.resize(payload_bytes);
  for (size_t i = 0; i < payload_bytes; ++i) m.payload[i] = static_cast<uint8_t>((i * 31) ^ seq);
  return m;
}

uint32_t TestDomain(uint32_t offset) {
  const char* text = std::getenv("ANYACT_TEST_DOMAIN_BASE");
  uint32_t base = 100;
  if (text != nullptr && *text != '\0') {
    char* end = nullptr;
    const long v = std::strtol(text, &end, 10);
    if (*end != '\0' || v < 0 || v > long{transport::kMaxDomainId - kMaxTestDomainOffset}) {
      throw core::ConfigError(
          "tests", "ANYACT_TEST_DOMAIN_BASE", text,
          "must be in 0.." + std::to_string(transport::kMaxDomainId - kMaxTestDomainOffset) +
              " (tests use base + 0.." + std::to_string(kMaxTestDomainOffset) + ")");
    }
    base = static_cast<uint32_t>(v);
  }
  if (offset > kMaxTestDomainOffset) {
    throw core::ConfigError("tests", "domain offset", std::to_string(offset),
                            "must be in 0.." + std::to_string(kMaxTestDomainOffset));
  }
  return base + offset;
}

}  // namespace anyact::testing
