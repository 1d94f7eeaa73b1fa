#pragma once
// Video through the ffmpeg program.

#include <string>

namespace swish::render {

// The ffmpeg program on PATH, or "" if there is none.
std::string find_ffmpeg();

// Encodes DIR/frame_%05d.png from `first` into `out` (H.264, yuv420p, even
// dimensions, at fps), written as "<out>.part.mp4" and renamed when whole.
// Throws std::runtime_error with ffmpeg's complaint on failure.
void encode_video(const std::string& frames_dir, int first, int fps, const std::string& out);

}  // namespace swish::render
