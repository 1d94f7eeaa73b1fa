#include "video.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace swish::render {

std::string find_ffmpeg() {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "/usr/bin:/bin");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    const std::string candidate = (dir.empty() ? "." : dir) + "/ffmpeg";
    if (access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return "";
}

void encode_video(const std::string& frames_dir, int first, int fps, const std::string& out) {
  const std::string ffmpeg = find_ffmpeg();
  if (ffmpeg.empty()) throw std::runtime_error("--video needs the ffmpeg program, which is not on PATH (apt-get install ffmpeg)");
  const std::string tmp = out + ".part.mp4";
  const std::string log = out + ".ffmpeg.log";
  std::vector<std::string> args = {ffmpeg, "-y", "-loglevel", "error", "-framerate", std::to_string(fps),
                                   "-start_number", std::to_string(first), "-i", frames_dir + "/frame_%05d.png",
                                   "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-c:v", "libx264", "-pix_fmt", "yuv420p",
                                   "-r", std::to_string(fps), "-threads", "2", tmp};
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("cannot start ffmpeg");
  if (pid == 0) {
    std::FILE* err = std::freopen(log.c_str(), "w", stderr);
    (void)err;
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(ffmpeg.c_str(), argv.data());
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::string complaint;
    if (std::FILE* f = std::fopen(log.c_str(), "r")) {
      char buf[512];
      while (std::fgets(buf, sizeof buf, f)) complaint += buf;
      std::fclose(f);
    }
    std::filesystem::remove(tmp);
    std::filesystem::remove(log);
    while (!complaint.empty() && complaint.back() == '\n') complaint.pop_back();
    throw std::runtime_error("ffmpeg failed to encode " + out + (complaint.empty() ? "" : ": " + complaint));
  }
  std::filesystem::remove(log);
  std::filesystem::rename(tmp, out);
}

}  // namespace swish::render
