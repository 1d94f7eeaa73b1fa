#include "io/frame_writer.hpp"

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <cstdio>
#include <stdexcept>

#include "io/frame_files.hpp"
#include "io/png_io.hpp"

namespace swish::io {

FrameWriter::FrameWriter(std::string dir, int threads, int queue) : dir_(std::move(dir)), queue_limit_(queue) {
  for (int k = 0; k < std::max(1, threads); ++k) threads_.emplace_back([this] { work(); });
}

FrameWriter::~FrameWriter() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  ready_.notify_all();
  for (auto& t : threads_) t.join();
}

void FrameWriter::work() {
  // Encoding yields to drawing: the renderer's threads (llvmpipe's among
  // them) take the cores first, and PNG encoding fills the time they leave,
  // as when llvmpipe bins a frame on one thread.
  setpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)), 10);
  while (true) {
    std::pair<int, Image> job;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      ready_.wait(lock, [&] { return stop_ || !queue_.empty(); });
      if (queue_.empty()) return;
      job = std::move(queue_.front());
      queue_.pop_front();
      ++busy_;
    }
    space_.notify_one();
    std::string err;
    try {
      write_png(frame_path(dir_, job.first), job.second);
    } catch (const std::exception& e) {
      err = e.what();
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      --busy_;
      if (err.empty())
        ++written_;
      else if (error_.empty())
        error_ = err;
    }
    idle_.notify_all();
  }
}

void FrameWriter::submit(int index, Image image) {
  std::unique_lock<std::mutex> lock(mutex_);
  space_.wait(lock, [&] { return static_cast<int>(queue_.size()) < queue_limit_ || !error_.empty(); });
  if (!error_.empty()) throw std::runtime_error(error_);
  queue_.emplace_back(index, std::move(image));
  lock.unlock();
  ready_.notify_one();
}

void FrameWriter::finish() {
  std::unique_lock<std::mutex> lock(mutex_);
  idle_.wait(lock, [&] { return queue_.empty() && busy_ == 0; });
  if (!error_.empty()) throw std::runtime_error(error_);
}

int FrameWriter::written() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return written_;
}

}  // namespace swish::io
