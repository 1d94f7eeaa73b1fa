#include "video.hpp"

#include "process.hpp"
#include "limits.hpp"
#include "text_io.hpp"

#include <stdexcept>
#include <vector>

namespace swish::render {

std::string find_ffmpeg() { return find_program("ffmpeg"); }

void encode_video(const std::string& frames_dir, int first, int count, int fps, const std::string& out) {
  const std::string ffmpeg = find_ffmpeg();
  if (ffmpeg.empty()) throw std::runtime_error("--video needs the ffmpeg program, which is not on PATH (apt-get install ffmpeg)");
  WholeFile file(out);
  const std::vector<std::string> args = {
      ffmpeg, "-nostdin", "-y", "-loglevel", "error", "-framerate", std::to_string(fps), "-start_number",
      std::to_string(first), "-i", frames_dir + "/frame_%05d.png", "-frames:v", std::to_string(count), "-vf",
      "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-c:v", "libx264", "-pix_fmt", "yuv420p", "-r", std::to_string(fps),
      "-threads", "2", "-f", "mp4", "/dev/fd/3"};
  const Finished f = run_to_end(args, file.fd());
  swish::honour_stop_request();
  if (f.code != 0) {
    const std::string why = last_lines(f.stderr_text, 2);
    throw std::runtime_error("ffmpeg failed to encode " + out + " (exit " + std::to_string(f.code) + ")" +
                             (why.empty() ? "" : ": " + why));
  }
  file.commit();
}

}  // namespace swish::render
