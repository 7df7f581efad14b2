#include "transport/validate.h"

#include <cmath>

#include <gtest/gtest.h>

#include "tests/integration/transport/samples.h"

namespace anyact::msg {
namespace {

void ExpectRejected(const core::Status& s, const std::string& fragment) {
  EXPECT_FALSE(s.ok());
  EXPECT_EQ(s.code(), core::StatusCode::kInvalidArgument);
  EXPECT_NE(s.message().find(fragment), std::string::npos) << s.message();
}

TEST(ValidateTest, CanonicalSamplesAreValid) {
  EXPECT_TRUE(Validate(testing::SampleObservation(1, 0)).ok());
  EXPECT_TRUE(Validate(testing::SampleJpegObservation()).ok());
  EXPECT_TRUE(Validate(testing::SampleLatentAction(Precision::kFp32)).ok());
  EXPECT_TRUE(Validate(testing::SampleLatentAction(Precision::kFp16)).ok());
  EXPECT_TRUE(Validate(testing::SampleEmbodimentInfo()).ok());
  EXPECT_TRUE(Validate(testing::SampleServerStatus()).ok());
  EXPECT_TRUE(Validate(testing::SampleEpisodeEvent()).ok());
  EXPECT_TRUE(Validate(testing::SampleActionChunk()).ok());
  EXPECT_TRUE(Validate(testing::SamplePing(0, 10)).ok());
}

TEST(ValidateTest, OutOfBoundSequenceIsRejected) {
  Observation m = testing::SampleObservation(1, 0);
  m.proprio.assign(kMaxProprio + 1, 0.f);
  ExpectRejected(Validate(m), "Observation: proprio has 65 elements, at most 64 allowed");
  ActionChunk c = testing::SampleActionChunk();
  c.chunk_size = 100;
  c.action_dim = 41;
  c.actions.assign(4100, 0.f);
  ExpectRejected(Validate(c), "actions has 4100 elements, at most 4096 allowed");
}

TEST(ValidateTest, NanEmbeddingIsRejected) {
  LatentAction m = testing::SampleLatentAction(Precision::kFp32);
  m.action_embeddings[3] = std::nanf("");
  ExpectRejected(Validate(m), "LatentAction: action_embeddings[3] is not finite");
  m = testing::SampleLatentAction(Precision::kFp32);
  m.visual_embeddings.back() = INFINITY;
  ExpectRejected(Validate(m), "visual_embeddings[127] is not finite");
}

TEST(ValidateTest, UnknownTokenIdIsRejected) {
  LatentAction m = testing::SampleLatentAction(Precision::kFp32);
  m.tokens[1] = kNumCodes;
  ExpectRejected(Validate(m), "tokens[1] = 16 is not a token id (0..15)");
  Observation o = testing::SampleObservation(1, 0);
  o.history_tokens[3] = 200;
  ExpectRejected(Validate(o), "history_tokens[3] = 200 is not a token id");
}

TEST(ValidateTest, EmptyIdsAreRejected) {
  ExpectRejected(Validate(testing::SampleObservation(0, 0)), "embodiment_id is empty");
  EmbodimentInfo info = testing::SampleEmbodimentInfo();
  info.name.clear();
  ExpectRejected(Validate(info), "EmbodimentInfo: name is empty");
  Ping p = testing::SamplePing(0, 1);
  p.sender_id = 0;
  ExpectRejected(Validate(p), "sender_id is empty");
}

TEST(ValidateTest, InconsistentShapesAreRejected) {
  Observation o = testing::SampleObservation(1, 0);
  o.image.pop_back();
  ExpectRejected(Validate(o), "image has 383 bytes, 16x8x3 = 384 expected");
  LatentAction l = testing::SampleLatentAction(Precision::kFp32);
  l.embed_dim = 9;
  ExpectRejected(Validate(l), "action_embeddings has 32 values, 4 x embed_dim 9 expected");
}

TEST(ValidateTest, OverlongAndNulStringsAreRejected) {
  Observation o = testing::SampleObservation(1, 0);
  o.instruction.assign(kMaxInstructionChars + 1, 'a');
  ExpectRejected(Validate(o), "instruction has 513 characters, at most 511 allowed");
  // Fast DDS cuts a longer string to its bound, so a string filling the bound is refused too.
  o.instruction.assign(kMaxInstructionChars, 'a');
  ExpectRejected(Validate(o), "instruction has 512 characters, at most 511 allowed");
  o.instruction.assign(kMaxInstructionLength, 'a');
  EXPECT_TRUE(Validate(o).ok());
  EmbodimentInfo info = testing::SampleEmbodimentInfo();
  info.name.assign(kNameChars, 'r');
  ExpectRejected(Validate(info), "name has 64 characters, at most 63 allowed");
  EpisodeEvent e = testing::SampleEpisodeEvent();
  e.task = std::string("open\0drawer", 11);
  ExpectRejected(Validate(e), "task contains a NUL character");
}

TEST(ValidateTest, EncodedFramesMustBeWhatTheyDeclare) {
  Observation o = testing::SampleJpegObservation();  // a JPEG header of 16x8
  o.image_width = 640;
  o.image_height = 480;
  ExpectRejected(Validate(o), "image is a JPEG of 16x8, 640x480 declared");
  o = testing::SampleJpegObservation();
  o.image = {1, 2, 3, 4, 5};
  ExpectRejected(Validate(o), "image (5 bytes) has no JPEG header");
  o = testing::SampleJpegObservation();
  o.image_encoding = ImageEncoding::kPng;
  ExpectRejected(Validate(o), "has no PNG header");
  // A small file that would decode to 1.2 GB is refused before anything decodes it.
  o = testing::SampleJpegObservation();
  o.image_width = o.image_height = 20000;
  ExpectRejected(Validate(o), "image decodes to 20000x20000x3 = 1200000000 bytes, at most");
  o = testing::SampleObservation(1, 0);
  o.image_width = 0;
  o.image.clear();
  ExpectRejected(Validate(o), "image is 0x8 (no pixels)");
}

TEST(ValidateTest, EpisodeIdsAndRangesAreChecked) {
  Observation o = testing::SampleObservation(1, 0);
  o.episode_id = 0;
  ExpectRejected(Validate(o), "Observation: episode_id is empty");
  EmbodimentInfo info = testing::SampleEmbodimentInfo();
  info.action_dim = 7;
  info.chunk_size = 600;
  ExpectRejected(Validate(info), "chunk_size 600 x action_dim 7 = 4200 actions, at most 4096");
  ServerStatus st = testing::SampleServerStatus();
  st.latency_p50_ms = st.latency_p99_ms + 1;
  ExpectRejected(Validate(st), "latency_p50_ms = 41.5 above latency_p99_ms = 40.5");
  st = testing::SampleServerStatus();
  st.mean_batch_size = -1;
  ExpectRejected(Validate(st), "mean_batch_size = -1 (< 0)");
  st = testing::SampleServerStatus();
  st.latency_p50_ms = -2;
  ExpectRejected(Validate(st), "latency_p50_ms = -2 (< 0)");
}

TEST(ValidateTest, UnknownEnumValuesAreRejected) {
  LatentAction l = testing::SampleLatentAction(Precision::kFp32);
  l.precision = static_cast<Precision>(7);
  ExpectRejected(Validate(l), "precision = 7 is not a known value");
}

// The ids are on the wire and in recorded episodes, so they are pinned to FNV-1a's values
// (computed outside this code base), not only compared with themselves.
TEST(ValidateTest, EmbodimentIdFromNameIsStableAndNonZero) {
  EXPECT_EQ(EmbodimentIdFromName("arm7_libero"), 0x5f243e6eu);
  EXPECT_EQ(EmbodimentIdFromName("arm7"), 0x58fb31a6u);
  EXPECT_NE(EmbodimentIdFromName("arm7_libero"), EmbodimentIdFromName("arm6_side"));
  EXPECT_EQ(EmbodimentIdFromName(""), 0x811c9dc5u);
}

}  // namespace
}  // namespace anyact::msg
