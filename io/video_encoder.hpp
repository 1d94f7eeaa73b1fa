#pragma once
// A video written while the frames are drawn: ffmpeg reads raw RGBA frames
// on a pipe, so no PNG is needed and the encode runs beside the drawing. The
// file appears under its name only once it is whole.

#include <sys/types.h>

#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

#include "io/image.hpp"
#include "io/text_io.hpp"
#include "io/video_format.hpp"

namespace swish::io {

class VideoEncoder {
 public:
  // Starts ffmpeg for `width` x `height` frames into `out`. Throws
  // std::runtime_error when ffmpeg is missing or cannot start.
  VideoEncoder(const std::string& out, const VideoFormat& format, const VideoSettings& settings, int width, int height);
  // Unfinished (an error, a stop): ends ffmpeg and leaves no file.
  ~VideoEncoder();
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  // Queues the next frame (blocks while three wait). Throws the
  // encoder's error once ffmpeg has failed.
  void submit(Image image);
  // Sends the rest, waits for ffmpeg and names the file; `encoded` is told
  // the frames encoded so far meanwhile (the count changes about five times
  // a second). Throws std::runtime_error with ffmpeg's last lines when it
  // failed, and process.hpp's Stopped as soon as `stop` says true (the
  // encoder's destructor then ends ffmpeg and leaves no file).
  void finish(const std::function<void(int)>& encoded = {}, const std::function<bool()>& stop = {});
  // Frames ffmpeg reports done (from its -progress file, read at most five
  // times a second), or 0.
  int encoded();

 private:
  void work();
  [[noreturn]] void fail_with_ffmpeg_message(int code);
  std::string out_;
  WholeFile file_;
  std::string progress_path_;  // ours, to read ffmpeg's reports in progress_fd_
  int progress_fd_ = -1;
  int encoded_ = 0;
  std::chrono::steady_clock::time_point last_read_{};
  pid_t pid_ = -1;
  int stdin_fd_ = -1, stderr_fd_ = -1;
  std::mutex mutex_;
  std::condition_variable ready_, space_;
  std::deque<Image> queue_;
  bool closing_ = false, broken_ = false, finished_ = false;
  std::thread thread_;
};

}  // namespace swish::io
