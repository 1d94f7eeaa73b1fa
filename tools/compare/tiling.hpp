#pragma once
// The comparison's video: the variants' frame folders tiled into one
// labelled video (and a GIF) with ffmpeg.

#include <functional>
#include <string>
#include <vector>

#include "io/video_format.hpp"
#include "tools/compare/results.hpp"

namespace swish::cli::compare {

// Tiles the results' frames into `out` (in the format its extension names,
// at `video`'s --crf and --preset; its fps is the variants') and, when `gif` is not empty, a GIF
// (palettegen/paletteuse). A variant the stability monitor stopped keeps its last good frame, marked UNSTABLE with the
// simulated time. `progress(frames done, total)` is called as ffmpeg goes. `cost` false leaves the measured cost off
// the tiles, so that the video is the same bit for bit from run to run. Throws std::runtime_error with ffmpeg's
// complaint.
void assemble(const std::vector<Result>& results, int rows, int columns, const std::string& out, const std::string& gif,
              bool cost, io::VideoSettings video, const std::function<void(int, int)>& progress);

}  // namespace swish::cli::compare
