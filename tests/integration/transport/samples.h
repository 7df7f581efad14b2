#pragma once
// Canonical samples with every field set, shared by the test and its peer process, so that a
// round trip can be checked field for field.

#include "transport/messages.h"

namespace anyact::testing {

msg::Observation SampleObservation(uint32_t embodiment_id, uint32_t step);
// A compressed frame: exercises image_encoding, which the raw sample leaves at its zero.
msg::Observation SampleJpegObservation();
msg::LatentAction SampleLatentAction(msg::Precision precision);
msg::EmbodimentInfo SampleEmbodimentInfo();
msg::ServerStatus SampleServerStatus();
msg::EpisodeEvent SampleEpisodeEvent();
msg::ActionChunk SampleActionChunk();
msg::Ping SamplePing(uint64_t seq, size_t payload_bytes);

// Each test case runs on its own domain: base (ANYACT_TEST_DOMAIN_BASE, default 100) + offset.
// Offsets are 0..kMaxTestDomainOffset, so a run holds a window of 99 domains; a base or offset
// that would leave 0..229 throws core::ConfigError naming it rather than reusing another domain.
inline constexpr uint32_t kMaxTestDomainOffset = 98;
uint32_t TestDomain(uint32_t offset);

}  // namespace anyact::testing
