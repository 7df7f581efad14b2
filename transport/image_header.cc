#include "transport/image_header.h"

#include <array>
#include <cstring>

namespace anyact::msg {
namespace {

uint32_t Be16(const uint8_t* p) { return uint32_t{p[0]} << 8 | p[1]; }
uint32_t Be32(const uint8_t* p) { return Be16(p) << 16 | Be16(p + 2); }

constexpr std::array<uint8_t, 8> kPngSignature = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};

}  // namespace

std::optional<ImageSize> PngSize(const std::vector<uint8_t>& b) {
  // signature (8), then the IHDR chunk: length (4) = 13, type "IHDR", width (4), height (4).
  if (b.size() < 24 || std::memcmp(b.data(), kPngSignature.data(), 8) != 0) return std::nullopt;
  if (Be32(&b[8]) != 13 || std::memcmp(&b[12], "IHDR", 4) != 0) return std::nullopt;
  return ImageSize{Be32(&b[16]), Be32(&b[20])};
}

std::optional<ImageSize> JpegSize(const std::vector<uint8_t>& b) {
  if (b.size() < 4 || b[0] != 0xff || b[1] != 0xd8) return std::nullopt;
  size_t i = 2;
  while (i + 4 <= b.size()) {
    if (b[i] != 0xff) return std::nullopt;  // every segment starts with a marker
    const uint8_t marker = b[i + 1];
    if (marker == 0xff) {  // fill byte before a marker
      ++i;
      continue;
    }
    if (marker == 0xd8 || (marker >= 0xd0 && marker <= 0xd7) || marker == 0x01) {
      i += 2;  // markers without a length
      continue;
    }
    if (marker == 0xda || marker == 0xd9) return std::nullopt;  // scan or end before a frame
    const size_t length = Be16(&b[i + 2]);
    if (length < 2 || i + 2 + length > b.size()) return std::nullopt;
    // SOF0..SOF15 except DHT (c4), JPG (c8) and DAC (cc): precision (1), height (2), width (2).
    const bool frame =
        marker >= 0xc0 && marker <= 0xcf && marker != 0xc4 && marker != 0xc8 && marker != 0xcc;
    if (frame) {
      if (length < 7) return std::nullopt;
      return ImageSize{Be16(&b[i + 7]), Be16(&b[i + 5])};
    }
    i += 2 + length;
  }
  return std::nullopt;
}

}  // namespace anyact::msg
