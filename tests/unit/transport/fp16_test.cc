#include "transport/fp16.h"

#include <cmath>

#include <gtest/gtest.h>

#include "transport/embedding_codec.h"

namespace anyact::msg {
namespace {

TEST(Fp16Test, ExactValuesRoundTrip) {
  for (float f : {0.f, -0.f, 1.f, -2.5f, 0.125f, 65504.f, 6.103515625e-05f, 5.9604645e-08f}) {
    EXPECT_EQ(HalfToFloat(FloatToHalf(f)), f) << f;
  }
}

TEST(Fp16Test, KnownBitPatterns) {
  EXPECT_EQ(FloatToHalf(1.f), 0x3c00);
  EXPECT_EQ(FloatToHalf(-2.f), 0xc000);
  EXPECT_EQ(FloatToHalf(65504.f), 0x7bff);
  EXPECT_EQ(FloatToHalf(1e6f), 0x7c00);       // overflow to infinity
  EXPECT_EQ(FloatToHalf(5.9604645e-08f), 1);  // smallest subnormal
  EXPECT_EQ(FloatToHalf(1e-10f), 0);          // underflow to zero
}

TEST(Fp16Test, RoundsToNearestEven) {
  // 1 + 2^-11 lies halfway between 1 and the next half (1 + 2^-10): ties go to even (1).
  EXPECT_EQ(FloatToHalf(1.f + std::ldexp(1.f, -11)), 0x3c00);
  // 1 + 3 * 2^-11 lies halfway between 1 + 2^-10 and 1 + 2^-9: ties go to even (1 + 2^-9).
  EXPECT_EQ(FloatToHalf(1.f + 3 * std::ldexp(1.f, -11)), 0x3c02);
  EXPECT_NEAR(HalfToFloat(FloatToHalf(0.1f)), 0.1f, 1e-4f);
}

TEST(Fp16Test, NanAndInfinitySurvive) {
  EXPECT_TRUE(std::isnan(HalfToFloat(FloatToHalf(std::nanf("")))));
  EXPECT_EQ(HalfToFloat(FloatToHalf(-INFINITY)), -INFINITY);
}

TEST(EmbeddingCodecTest, Fp16HalvesTheBytesAndRoundTrips) {
  const std::vector<float> v = {0.5f, -1.25f, 3.f, 0.f};
  std::vector<uint8_t> bytes(EncodedEmbeddingBytes(v.size(), Precision::kFp16));
  EXPECT_EQ(bytes.size(), 8u);
  EncodeEmbeddings(v, Precision::kFp16, bytes.data());
  std::vector<float> out;
  std::string why;
  ASSERT_TRUE(DecodeEmbeddings(bytes.data(), bytes.size(), Precision::kFp16, &out, &why));
  EXPECT_EQ(out, v);
}

TEST(EmbeddingCodecTest, ByteCountThatDoesNotFitIsRejected) {
  std::vector<uint8_t> bytes(7);
  std::vector<float> out;
  std::string why;
  EXPECT_FALSE(DecodeEmbeddings(bytes.data(), bytes.size(), Precision::kFp32, &out, &why));
  EXPECT_EQ(why, "embedding bytes 7 is not a multiple of 4");
  EXPECT_FALSE(DecodeEmbeddings(bytes.data(), 6, static_cast<Precision>(3), &out, &why));
  EXPECT_EQ(why, "precision = 3 is not a known value");
}

}  // namespace
}  // namespace anyact::msg
