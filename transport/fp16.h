#pragma once
// IEEE 754 half precision, for embeddings on the wire (round to nearest even).

#include <cstdint>

namespace anyact::msg {

uint16_t FloatToHalf(float f);
float HalfToFloat(uint16_t h);

}  // namespace anyact::msg
