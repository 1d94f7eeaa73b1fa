#pragma once
// PNG files: read through libpng; written as RGB with the SUB filter,
// compressed by libdeflate at level 1 (half the CPU time of zlib's fastest
// setting for a smaller file, measured on a 1280 x 720 frame).

#include <cstdint>
#include <string>
#include <vector>

#include "io/image.hpp"

namespace swish::io {

// What an image read may take: checked against the file's header before its
// pixels are allocated.
struct PngLimits {
  int max_side = 16384;    // pixels (the GL's largest texture, for textures)
  double max_bytes = 4e9;  // as RGBA
};

// Reads an 8-bit PNG (grey, RGB or RGBA) as RGBA. Throws std::runtime_error
// naming the file on failure (libpng's own message in brackets).
Image read_png(const std::string& path, const PngLimits& limits = {});

// Writes `path` whole (text_io.hpp's WholeFile), so a reader never sees half
// a frame under the final name. Throws naming the file.
void write_png(const std::string& path, const Image& image);

// The bytes of that PNG file.
std::vector<std::uint8_t> encode_png(const Image& image);

}  // namespace swish::io
