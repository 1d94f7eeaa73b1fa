#pragma once
// The video files swish writes: the container and codec follow the file's
// extension (.mp4 H.264, .mkv H.264, .webm VP9, .mov ProRes 422 HQ, .gif
// with a palette made for each frame), with the quality and speed settings
// each codec takes. One table, for render's --video and compare's -o.

#include <string>
#include <vector>

namespace swish::io {

struct VideoFormat {
  std::string extension;    // ".mp4"
  std::string description;  // "H.264 in MP4"
  std::string muxer;        // ffmpeg's -f
  int crf_default = -1;     // -1: the codec takes no --crf
  int crf_max = -1;
  bool takes_preset = false;
};

// Every format, in the order the help lists them.
const std::vector<VideoFormat>& video_formats();

// The format `path` ends in (case-insensitive), or nullptr.
const VideoFormat* video_format_for(const std::string& path);

// ".mp4, .mkv, .webm, .mov, .gif"
std::string video_extensions();

// The x264 speed presets, fastest first.
const std::vector<std::string>& video_presets();
inline constexpr const char* kDefaultPreset = "faster";

// What a user chose; crf -1 and preset "" take the format's defaults.
struct VideoSettings {
  int fps = 60;
  int crf = -1;
  std::string preset;
};

// The reason `settings` do not fit `format` ("--crf 70: H.264 takes 0 (best)
// to 51"), or "" when they do.
std::string video_settings_problem(const VideoFormat& format, const VideoSettings& settings);

// What ffmpeg is told for `format`: the filter chain frames (RGB) go
// through (even dimensions, the colour conversion, a GIF's palettes), to put
// in -vf or at the end of a filter graph; and the arguments after it (codec,
// quality, colour tags, muxer), before the output file.
struct VideoOutput {
  std::string filter;
  std::vector<std::string> args;
};
VideoOutput video_output(const VideoFormat& format, const VideoSettings& settings);

// The frame rate a file of `format` plays at: `fps`, except that a GIF's
// frame delays are whole hundredths of a second and browsers slow delays
// under 2/100 s, so a GIF above 50 fps keeps every n-th frame.
int video_fps(const VideoFormat& format, int fps);

// "H.264 in MP4, crf 18, preset faster, 60 fps": what was written.
std::string video_summary(const VideoFormat& format, const VideoSettings& settings);

}  // namespace swish::io
