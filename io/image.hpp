#pragma once
// An RGBA8 image, rows top to bottom.

#include <cstdint>
#include <vector>

namespace swish::io {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // (height x width x 4)
  std::uint8_t* row(int y) { return rgba.data() + static_cast<std::size_t>(y) * width * 4; }
  const std::uint8_t* row(int y) const { return rgba.data() + static_cast<std::size_t>(y) * width * 4; }
};

}  // namespace swish::io
