#pragma once
// PNG files through libpng.

#include <string>

#include "image.hpp"

namespace swish::render {

// Reads an 8-bit PNG (grey, RGB or RGBA) as RGBA. Throws std::runtime_error
// naming the file on failure.
Image read_png(const std::string& path);

// Writes `path` whole: encoded into "<path>.part" then renamed, so a reader
// never sees half a frame under the final name. As RGB (frames are opaque),
// the SUB filter and zlib's RLE strategy at level 1: several times faster
// than libpng's defaults for somewhat larger files.
void write_png(const std::string& path, const Image& image);

}  // namespace swish::render
