#include "transport/embedding_codec.h"

#include <cstring>

#include <fmt/format.h>

#include "transport/fp16.h"

namespace anyact::msg {

size_t EncodedEmbeddingBytes(size_t values, Precision precision) {
  return values * (precision == Precision::kFp16 ? 2 : 4);
}

void EncodeEmbeddings(const std::vector<float>& values, Precision precision, uint8_t* out) {
  if (precision == Precision::kFp32) {
    std::memcpy(out, values.data(), values.size() * 4);
    return;
  }
  for (size_t i = 0; i < values.size(); ++i) {
    const uint16_t h = FloatToHalf(values[i]);
    std::memcpy(out + 2 * i, &h, 2);
  }
}

bool DecodeEmbeddings(const uint8_t* data, size_t bytes, Precision precision,
                      std::vector<float>* out, std::string* why) {
  if (precision != Precision::kFp32 && precision != Precision::kFp16) {
    *why = fmt::format("precision = {} is not a known value", static_cast<int>(precision));
    return false;
  }
  const size_t per = precision == Precision::kFp16 ? 2 : 4;
  if (bytes % per != 0) {
    *why = fmt::format("embedding bytes {} is not a multiple of {}", bytes, per);
    return false;
  }
  out->resize(bytes / per);
  if (per == 4) {
    if (bytes) std::memcpy(out->data(), data, bytes);
    return true;
  }
  for (size_t i = 0; i < out->size(); ++i) {
    uint16_t h;
    std::memcpy(&h, data + 2 * i, 2);
    (*out)[i] = HalfToFloat(h);
  }
  return true;
}

}  // namespace anyact::msg
