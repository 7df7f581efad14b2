#pragma once
// The size an encoded frame declares in its own header (PNG IHDR, JPEG SOFn), read without
// decoding it: the validator compares it with the Observation's width and height, so a frame that
// would decode to another size, or to gigabytes, is refused before anything decodes it.

#include <cstdint>
#include <optional>
#include <vector>

namespace anyact::msg {

struct ImageSize {
  uint32_t width = 0;
  uint32_t height = 0;
};

// nullopt when the bytes are not a PNG (signature and IHDR) or a JPEG (SOI, then a frame header
// before the first scan).
std::optional<ImageSize> PngSize(const std::vector<uint8_t>& bytes);
std::optional<ImageSize> JpegSize(const std::vector<uint8_t>& bytes);

}  // namespace anyact::msg
