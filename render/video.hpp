#pragma once
// Video through the ffmpeg program.

#include <string>

namespace swish::render {

// The ffmpeg program on PATH, or "" if there is none.
std::string find_ffmpeg();

// Encodes `count` frames DIR/frame_%05d.png from `first` into `out` (H.264,
// yuv420p, even dimensions, at fps), written whole (text_io.hpp's
// WholeFile, which ffmpeg writes through /dev/fd/3). Throws
// std::runtime_error with ffmpeg's last error line on failure, and
// StopRequested when a stop was requested meanwhile.
void encode_video(const std::string& frames_dir, int first, int count, int fps, const std::string& out);

}  // namespace swish::render
