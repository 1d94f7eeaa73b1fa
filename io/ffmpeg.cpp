#include "io/ffmpeg.hpp"

#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <vector>

#include "io/process.hpp"
#include "io/text_io.hpp"

namespace swish::io {

std::string find_ffmpeg() { return find_program("ffmpeg"); }

int frames_in_progress_file(const std::string& path) {
  std::ifstream in(path);
  int last = -1;
  for (std::string line; std::getline(in, line);)
    if (line.rfind("frame=", 0) == 0) last = std::atoi(line.c_str() + 6);
  return last;
}

void run_ffmpeg(const FfmpegJob& job, const std::string& needed_by, const std::string& what) {
  const std::string ffmpeg = find_ffmpeg();
  if (ffmpeg.empty())
    throw std::runtime_error(needed_by + " needs the ffmpeg program, which is not on PATH (apt-get install ffmpeg)");
  std::vector<std::string> argv = {ffmpeg, "-nostdin", "-y", "-loglevel", "error"};
  if (!job.progress_file.empty()) argv.insert(argv.end(), {"-progress", job.progress_file, "-nostats"});
  argv.insert(argv.end(), job.args.begin(), job.args.end());
  RunOptions options;
  options.inherit_fd = job.output_fd;
  options.inherit_fd4 = job.input_fd;
  options.stop = job.stop;
  if (job.frames_done && !job.progress_file.empty())
    options.tick = [&] {
      const int done = frames_in_progress_file(job.progress_file);
      if (done >= 0) job.frames_done(done);
    };
  const Finished f = run_to_end(argv, options);
  if (f.code != 0) {
    const std::string why = last_lines(f.stderr_text, 2);
    throw std::runtime_error("ffmpeg failed to encode " + what + " (exit " + std::to_string(f.code) + ")" +
                             (why.empty() ? "" : ": " + why));
  }
}

}  // namespace swish::io
