#pragma once
// Embeddings travel as bytes, fp32 or fp16 (little-endian), chosen per message by its precision.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "transport/messages.h"

namespace anyact::msg {

size_t EncodedEmbeddingBytes(size_t values, Precision precision);
// Writes EncodedEmbeddingBytes(values.size(), precision) bytes to out.
void EncodeEmbeddings(const std::vector<float>& values, Precision precision, uint8_t* out);
// False (with the reason) when the byte count does not fit the precision.
bool DecodeEmbeddings(const uint8_t* data, size_t bytes, Precision precision,
                      std::vector<float>* out, std::string* why);

}  // namespace anyact::msg
