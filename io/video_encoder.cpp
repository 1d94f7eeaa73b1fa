#include "io/video_encoder.hpp"

#include <fcntl.h>
#include <pthread.h>
#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <stdexcept>
#include <vector>

#include "io/ffmpeg.hpp"
#include "io/process.hpp"

namespace swish::io {

namespace {
constexpr std::size_t kQueue = 3;

// Writes all of `n` bytes; false when the reader has gone.
bool write_all(int fd, const std::uint8_t* p, std::size_t n) {
  while (n > 0) {
    const ssize_t w = ::write(fd, p, n);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return false;
    p += w;
    n -= static_cast<std::size_t>(w);
  }
  return true;
}
}  // namespace

VideoEncoder::VideoEncoder(const std::string& out, const VideoFormat& format, const VideoSettings& settings, int width,
                           int height)
    : out_(out), file_(out) {
  const std::string ffmpeg = find_ffmpeg();
  if (ffmpeg.empty()) throw std::runtime_error("--video needs the ffmpeg program, which is not on PATH");
  int pipe_fds[2];
  if (::pipe2(pipe_fds, O_CLOEXEC) != 0) throw std::runtime_error("cannot start ffmpeg: no pipe");
  stderr_fd_ = ::memfd_create("swish-ffmpeg-stderr", MFD_CLOEXEC);
  // ffmpeg's progress reports go into an unnamed file too (its fd 4), so
  // that a kill -9 leaves no file behind; read back through /proc.
  progress_fd_ = ::memfd_create("swish-ffmpeg-progress", MFD_CLOEXEC);
  if (progress_fd_ >= 0) progress_path_ = "/proc/self/fd/" + std::to_string(progress_fd_);
  std::vector<std::string> argv = {ffmpeg, "-nostdin", "-y", "-loglevel", "error", "-nostats"};
  if (progress_fd_ >= 0) argv.insert(argv.end(), {"-progress", "/dev/fd/4", "-stats_period", "0.2"});
  argv.insert(argv.end(), {"-f", "rawvideo", "-pix_fmt", "rgba", "-video_size",
                           std::to_string(width) + "x" + std::to_string(height), "-framerate",
                           std::to_string(settings.fps), "-i", "pipe:0"});
  const VideoOutput output = video_output(format, settings);
  argv.insert(argv.end(), {"-vf", output.filter});
  argv.insert(argv.end(), output.args.begin(), output.args.end());
  argv.emplace_back("/dev/fd/3");
  try {
    ChildIo io;
    io.in = pipe_fds[0];
    io.err = stderr_fd_;
    io.fd3 = file_.fd();
    io.fd4 = progress_fd_;
    io.own_group = true;
    pid_ = spawn_child(argv, io);
  } catch (...) {
    ::close(pipe_fds[0]);
    ::close(pipe_fds[1]);
    throw;
  }
  ::close(pipe_fds[0]);
  stdin_fd_ = pipe_fds[1];
  thread_ = std::thread([this] { work(); });
}

VideoEncoder::~VideoEncoder() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    closing_ = true;
    if (!finished_) broken_ = true;  // the worker drops what is queued
    queue_.clear();
  }
  ready_.notify_all();
  space_.notify_all();
  if (thread_.joinable()) thread_.join();
  if (stdin_fd_ >= 0) ::close(stdin_fd_);
  if (pid_ > 0) {
    if (!finished_) ::kill(pid_, SIGKILL);
    wait_exit(pid_);
  }
  if (stderr_fd_ >= 0) ::close(stderr_fd_);
  if (progress_fd_ >= 0) ::close(progress_fd_);
}

void VideoEncoder::work() {
  // A write to a pipe whose reader has gone raises SIGPIPE in the writing
  // thread: blocked here, the write fails with EPIPE instead, and the
  // pending signal is taken off so that nothing else sees it.
  sigset_t pipe_signal;
  sigemptyset(&pipe_signal);
  sigaddset(&pipe_signal, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &pipe_signal, nullptr);
  while (true) {
    Image image;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      ready_.wait(lock, [&] { return !queue_.empty() || closing_; });
      if (queue_.empty() || broken_) break;
      image = std::move(queue_.front());
      queue_.pop_front();
    }
    space_.notify_all();
    if (!write_all(stdin_fd_, image.rgba.data(), image.rgba.size())) {
      const timespec now{0, 0};
      sigtimedwait(&pipe_signal, nullptr, &now);
      std::lock_guard<std::mutex> lock(mutex_);
      broken_ = true;
      queue_.clear();
      space_.notify_all();
      break;
    }
  }
}

void VideoEncoder::submit(Image image) {
  std::unique_lock<std::mutex> lock(mutex_);
  space_.wait(lock, [&] { return queue_.size() < kQueue || broken_; });
  if (broken_) {
    lock.unlock();
    ::close(stdin_fd_);
    stdin_fd_ = -1;
    fail_with_ffmpeg_message(wait_exit(pid_));
  }
  queue_.push_back(std::move(image));
  ready_.notify_one();
}

int VideoEncoder::encoded() {
  const auto now = std::chrono::steady_clock::now();
  if (progress_path_.empty() || now - last_read_ < std::chrono::milliseconds(200)) return encoded_;
  last_read_ = now;
  encoded_ = std::max(encoded_, frames_in_progress_file(progress_path_));
  return encoded_;
}

void VideoEncoder::finish(const std::function<void(int)>& encoded_so_far, const std::function<bool()>& stop) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    closing_ = true;
  }
  ready_.notify_all();
  thread_.join();
  ::close(stdin_fd_);
  stdin_fd_ = -1;
  int code = -1;
  while ((code = poll_exit(pid_)) < 0) {
    if (stop && stop()) throw Stopped();  // the destructor ends ffmpeg and leaves no file
    if (encoded_so_far) encoded_so_far(encoded());
    ::usleep(20000);
  }
  pid_ = -1;
  if (code != 0 || broken_) fail_with_ffmpeg_message(code);
  file_.commit();
  finished_ = true;
}

void VideoEncoder::fail_with_ffmpeg_message(int code) {
  pid_ = -1;
  std::string text;
  if (stderr_fd_ >= 0) {
    char buf[4096];
    ssize_t n = 0;
    ::lseek(stderr_fd_, 0, SEEK_SET);
    while ((n = ::read(stderr_fd_, buf, sizeof buf)) > 0 && text.size() < (1u << 20))
      text.append(buf, static_cast<std::size_t>(n));
  }
  const std::string why = last_lines(text, 2);
  throw std::runtime_error("ffmpeg failed to encode " + out_ + " (exit " + std::to_string(code) + ")" +
                           (why.empty() ? "" : ": " + why));
}

}  // namespace swish::io
