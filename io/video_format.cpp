#include "io/video_format.hpp"

#include <algorithm>
#include <cctype>

namespace swish::io {

const std::vector<VideoFormat>& video_formats() {
  static const std::vector<VideoFormat> formats = {
      {".mp4", "H.264 in MP4", "mp4", 18, 51, true},
      {".mkv", "H.264 in Matroska", "matroska", 18, 51, true},
      {".webm", "VP9 in WebM", "webm", 24, 63, true},
      {".mov", "ProRes 422 HQ in QuickTime", "mov", -1, -1, false},
      {".gif", "GIF, a palette for each frame", "gif", -1, -1, false},
  };
  return formats;
}

namespace {
std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}
bool is_h264(const VideoFormat& f) { return f.extension == ".mp4" || f.extension == ".mkv"; }

// VP9's -cpu-used for an x264 preset name: 5 (fastest of "good") to 0.
std::string vp9_speed(const std::string& preset) {
  const auto& p = video_presets();
  const auto at = static_cast<int>(std::find(p.begin(), p.end(), preset) - p.begin());
  return std::to_string(std::clamp(8 - at, 0, 5));
}

// RGB to BT.709 studio-range YUV at even dimensions.
std::string yuv_filter(const std::string& pix_fmt) {
  return "pad=ceil(iw/2)*2:ceil(ih/2)*2,scale=out_color_matrix=bt709:out_range=tv,format=" + pix_fmt;
}
// Tagged so that players convert it back alike.
const std::vector<std::string> kYuvTags = {"-colorspace", "bt709", "-color_primaries", "bt709",
                                           "-color_trc",  "bt709", "-color_range",     "tv"};
}  // namespace

const VideoFormat* video_format_for(const std::string& path) {
  const std::string p = lower(path);
  for (const VideoFormat& f : video_formats())
    if (p.size() > f.extension.size() && p.compare(p.size() - f.extension.size(), f.extension.size(), f.extension) == 0)
      return &f;
  return nullptr;
}

std::string video_extensions() {
  std::string list;
  for (const VideoFormat& f : video_formats()) list += (list.empty() ? "" : ", ") + f.extension;
  return list;
}

const std::vector<std::string>& video_presets() {
  static const std::vector<std::string> presets = {"ultrafast", "superfast", "veryfast", "faster",  "fast",
                                                   "medium",    "slow",      "slower",   "veryslow"};
  return presets;
}

std::string video_settings_problem(const VideoFormat& format, const VideoSettings& s) {
  if (s.crf >= 0 && format.crf_max < 0)
    return "--crf " + std::to_string(s.crf) + ": " + format.description + " (" + format.extension +
           ") takes no --crf; use .mp4, .mkv or .webm for a quality setting";
  if (s.crf > format.crf_max)
    return "--crf " + std::to_string(s.crf) + ": " + format.description + " takes 0 (best) to " +
           std::to_string(format.crf_max);
  if (!s.preset.empty() && !format.takes_preset)
    return "--preset " + s.preset + ": " + format.description + " (" + format.extension + ") takes no --preset";
  if (!s.preset.empty()) {
    const auto& p = video_presets();
    if (std::find(p.begin(), p.end(), s.preset) == p.end()) {
      std::string list;
      for (const std::string& name : p) list += (list.empty() ? "" : ", ") + name;
      return "--preset " + s.preset + ": not a preset; one of " + list;
    }
  }
  return "";
}

int video_fps(const VideoFormat& format, int fps) {
  if (format.extension != ".gif" || fps <= 50) return fps;
  return fps / ((fps + 49) / 50);
}

VideoOutput video_output(const VideoFormat& format, const VideoSettings& s) {
  const std::string crf = std::to_string(s.crf >= 0 ? s.crf : format.crf_default);
  const std::string preset = s.preset.empty() ? kDefaultPreset : s.preset;
  VideoOutput out;
  out.args = kYuvTags;
  if (is_h264(format)) {
    out.filter = yuv_filter("yuv420p");
    out.args.insert(out.args.end(), {"-c:v", "libx264", "-preset", preset, "-crf", crf});
  } else if (format.extension == ".webm") {
    out.filter = yuv_filter("yuv420p");
    out.args.insert(out.args.end(), {"-c:v", "libvpx-vp9", "-crf", crf, "-b:v", "0", "-deadline", "good", "-cpu-used",
                                     vp9_speed(preset), "-row-mt", "1"});
  } else if (format.extension == ".mov") {
    out.filter = yuv_filter("yuv422p10le");
    out.args.insert(out.args.end(), {"-c:v", "prores_ks", "-profile:v", "3", "-vendor", "apl0"});
  } else {
    out.filter = "format=rgb24,";
    const int fps = video_fps(format, s.fps);
    if (fps != s.fps) out.filter += "fps=" + std::to_string(fps) + ",";
    out.filter +=
        "split[a][b];[a]palettegen=stats_mode=single:reserve_transparent=0[p];[b][p]paletteuse=new=1:dither=bayer:"
        "bayer_scale=3";
    out.args = {"-loop", "0"};
  }
  out.args.insert(out.args.end(), {"-threads", "2", "-f", format.muxer});
  return out;
}

std::string video_summary(const VideoFormat& format, const VideoSettings& s) {
  std::string text = format.description;
  if (format.crf_max >= 0) text += ", crf " + std::to_string(s.crf >= 0 ? s.crf : format.crf_default);
  if (format.takes_preset) text += ", preset " + (s.preset.empty() ? std::string(kDefaultPreset) : s.preset);
  return text + ", " + std::to_string(video_fps(format, s.fps)) + " fps";
}

}  // namespace swish::io
