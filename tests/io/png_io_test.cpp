// PNG files: what is written reads back exactly, through a part file that
// never stays.

#include "io/png_io.hpp"

#include <gtest/gtest.h>

#include <filesystem>

namespace swish::io {
namespace {

TEST(PngIo, RoundTripIsExactAndLeavesNoPartFile) {
  Image img;
  img.width = 37;
  img.height = 11;
  img.rgba.resize(37 * 11 * 4);
  // Frames are opaque: alpha is not stored, and reads back as 255.
  for (std::size_t k = 0; k < img.rgba.size(); ++k)
    img.rgba[k] = k % 4 == 3 ? 255 : static_cast<std::uint8_t>((k * 7919) % 256);
  const std::string path = testing::TempDir() + "/swish_roundtrip.png";
  io::write_png(path, img);
  EXPECT_FALSE(std::filesystem::exists(path + ".part"));
  const Image back = io::read_png(path);
  EXPECT_EQ(back.width, 37);
  EXPECT_EQ(back.height, 11);
  EXPECT_TRUE(back.rgba == img.rgba);
  std::filesystem::remove(path);
}

// Noise does not compress: its 1.5 MB go into more than one IDAT chunk,
// and libpng must read them back as they were.
TEST(PngIo, ImagesOverOneIdatChunkRoundTrip) {
  Image img;
  img.width = 1024;
  img.height = 512;
  img.rgba.resize(std::size_t(1024) * 512 * 4);
  std::uint32_t x = 12345;
  for (std::size_t k = 0; k < img.rgba.size(); ++k) {
    x = x * 1664525u + 1013904223u;
    img.rgba[k] = k % 4 == 3 ? 255 : static_cast<std::uint8_t>(x >> 24);
  }
  const std::vector<std::uint8_t> bytes = encode_png(img);
  EXPECT_GT(bytes.size(), std::size_t(1) << 20);
  const std::string path = testing::TempDir() + "/swish_noise.png";
  io::write_png(path, img);
  EXPECT_EQ(std::filesystem::file_size(path), bytes.size());
  EXPECT_TRUE(io::read_png(path).rgba == img.rgba);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace swish::io
