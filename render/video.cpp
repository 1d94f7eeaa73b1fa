#include "video.hpp"

#include "process.hpp"
#include "text_io.hpp"

#include <filesystem>
#include <stdexcept>
#include <vector>

namespace swish::render {

std::string find_ffmpeg() { return find_program("ffmpeg"); }

void encode_video(const std::string& frames_dir, int first, int fps, const std::string& out) {
  const std::string ffmpeg = find_ffmpeg();
  if (ffmpeg.empty()) throw std::runtime_error("--video needs the ffmpeg program, which is not on PATH (apt-get install ffmpeg)");
  const std::string tmp = out + ".part.mp4";
  const std::string log = out + ".ffmpeg.log";
  std::vector<std::string> args = {ffmpeg, "-y", "-loglevel", "error", "-framerate", std::to_string(fps),
                                   "-start_number", std::to_string(first), "-i", frames_dir + "/frame_%05d.png",
                                   "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-c:v", "libx264", "-pix_fmt", "yuv420p",
                                   "-r", std::to_string(fps), "-threads", "2", tmp};
  const int code = wait_exit(spawn(args, "", log));
  if (code != 0) {
    const std::string complaint = read_text(log);
    std::filesystem::remove(tmp);
    std::filesystem::remove(log);
    throw std::runtime_error("ffmpeg failed to encode " + out + (complaint.empty() ? "" : ": " + complaint));
  }
  std::filesystem::remove(log);
  std::filesystem::rename(tmp, out);
}

}  // namespace swish::render
