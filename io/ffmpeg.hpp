#pragma once
// The ffmpeg program: the one place swish runs it (render's --video and
// compare's tiling both come here).

#include <functional>
#include <string>
#include <vector>

namespace swish::io {

// The ffmpeg program on PATH, or "" if there is none.
std::string find_ffmpeg();

// The frames ffmpeg's -progress file at `path` reports encoded so far, or -1
// before its first report.
int frames_in_progress_file(const std::string& path);

// One run of ffmpeg. `args` follow the program and its common flags
// (-y -nostdin -loglevel error); a job writing through /dev/fd/3 gives the
// descriptor as `output_fd` (a WholeFile's, so that nothing is left under the
// final name on failure).
struct FfmpegJob {
  std::vector<std::string> args;
  int output_fd = -1;
  int input_fd = -1;  // when >= 0: ffmpeg's /dev/fd/4 (an unnamed file read back, as compare's GIF from its video)
  std::string progress_file;             // when set: -progress FILE, read for frames_done
  std::function<void(int)> frames_done;  // frames encoded so far, about five times a second
  std::function<bool()> stop;            // polled; true ends ffmpeg (Stopped is thrown)
};

// Runs the job to its end. `needed_by` names who asked, for the message when
// ffmpeg is missing ("--video", "swish compare"); `what` names the output, for
// the message when ffmpeg fails. Throws std::runtime_error with ffmpeg's last
// error lines, and process.hpp's Stopped when `stop` asked it to end.
void run_ffmpeg(const FfmpegJob& job, const std::string& needed_by, const std::string& what);

}  // namespace swish::io
