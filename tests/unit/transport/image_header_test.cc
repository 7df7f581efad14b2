#include "transport/image_header.h"

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

namespace anyact::msg {
namespace {

std::vector<uint8_t> Encode(const char* ext, int width, int height, std::vector<int> params = {}) {
  cv::Mat m(height, width, CV_8UC3, cv::Scalar(10, 200, 30));
  std::vector<uint8_t> bytes;
  EXPECT_TRUE(cv::imencode(ext, m, bytes, params));
  return bytes;
}

TEST(ImageHeaderTest, ReadsTheSizeOfRealEncodings) {
  for (auto [w, h] : {std::pair{16, 8}, std::pair{224, 224}, std::pair{640, 1}}) {
    const auto png = PngSize(Encode(".png", w, h));
    ASSERT_TRUE(png.has_value());
    EXPECT_EQ(png->width, uint32_t(w));
    EXPECT_EQ(png->height, uint32_t(h));
    // Baseline and progressive JPEG have their frame header after other segments (APP0, DQT).
    for (int progressive : {0, 1}) {
      const auto jpeg = JpegSize(Encode(".jpg", w, h, {cv::IMWRITE_JPEG_PROGRESSIVE, progressive}));
      ASSERT_TRUE(jpeg.has_value()) << w << "x" << h << " progressive " << progressive;
      EXPECT_EQ(jpeg->width, uint32_t(w));
      EXPECT_EQ(jpeg->height, uint32_t(h));
    }
  }
}

TEST(ImageHeaderTest, RefusesBytesThatAreNotTheFormat) {
  const std::vector<uint8_t> png = Encode(".png", 16, 8);
  const std::vector<uint8_t> jpeg = Encode(".jpg", 16, 8);
  EXPECT_FALSE(PngSize(jpeg).has_value());
  EXPECT_FALSE(JpegSize(png).has_value());
  EXPECT_FALSE(PngSize({}).has_value());
  EXPECT_FALSE(JpegSize({0xff, 0xd8}).has_value());
  // Cut before the frame header: no size, and no read past the end.
  EXPECT_FALSE(JpegSize(std::vector<uint8_t>(jpeg.begin(), jpeg.begin() + 30)).has_value());
  EXPECT_FALSE(PngSize(std::vector<uint8_t>(png.begin(), png.begin() + 20)).has_value());
  // A segment length running past the end.
  EXPECT_FALSE(JpegSize({0xff, 0xd8, 0xff, 0xe0, 0xff, 0xff, 0, 0}).has_value());
}

}  // namespace
}  // namespace anyact::msg
