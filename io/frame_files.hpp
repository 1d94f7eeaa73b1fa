#pragma once
// The names of a run's frame files, in one place: frame_00000.png,
// frame_00001.png, ... (five digits at least; a frame past 99999 takes six).
// render writes them, snapshot keeps baselines by them, ffmpeg reads them
// by pattern and compare counts them.

#include <string>
#include <string_view>

namespace swish::io {

// "frame_00042.png"
std::string frame_file_name(int index);

// "DIR/frame_00042.png"
std::string frame_path(const std::string& dir, int index);

// The printf pattern of frame_file_name, for ffmpeg's image sequences.
inline constexpr const char* kFrameFilePattern = "frame_%05d.png";

// Whether `name` is a frame file's name (not a part file, not a snapshot
// alternative such as frame_00042_1.png).
bool is_frame_file_name(std::string_view name);

// Frame files the folder holds now (0 when it cannot be read).
int count_frame_files(const std::string& dir);

}  // namespace swish::io
