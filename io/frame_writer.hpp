#pragma once
// A small pool of threads that encode frames to PNG while the next frames
// simulate and render. Each frame is written whole (temporary name, then
// rename): frame_00000.png, frame_00001.png, ...

#include <condition_variable>
#include <deque>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "io/image.hpp"

namespace swish::io {

class FrameWriter {
 public:
  // At most `queue` frames wait for encoding; submit() blocks beyond that.
  FrameWriter(std::string dir, int threads, int queue);
  ~FrameWriter();
  // Queues frame `index`. Rethrows the first encoding error, if any.
  void submit(int index, Image image);
  // Waits until every queued frame is on disk; rethrows the first error.
  void finish();
  int written() const;

 private:
  void work();
  std::string dir_;
  int queue_limit_;
  mutable std::mutex mutex_;
  std::condition_variable ready_, space_, idle_;
  std::deque<std::pair<int, Image>> queue_;
  int busy_ = 0, written_ = 0;
  bool stop_ = false;
  std::string error_;
  std::vector<std::thread> threads_;
};

}  // namespace swish::io
