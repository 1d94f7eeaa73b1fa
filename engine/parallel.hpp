#pragma once
// A small pool of worker threads for the engine's data-parallel loops. Every
// loop run through it writes each output element from exactly one place, in a
// fixed order, so results are bit-identical whatever the thread count.

#include <cstddef>
#include <functional>

namespace swish {

// Threads the engine may use (>= 1; default: the hardware's count).
void set_thread_count(int n);
int thread_count();

// Runs body(begin, end) over [0, n) in contiguous chunks, one per thread, and
// returns when all are done. Below `grain` elements it runs inline.
void parallel_for(std::size_t n, const std::function<void(std::size_t, std::size_t)>& body, std::size_t grain = 4096);

// The threads of one parallel_team call: which one this is, how many there
// are, and a barrier they all pass together.
class Team {
 public:
  virtual ~Team() = default;
  virtual int part() const = 0;
  virtual int parts() const = 0;
  // Returns once every thread of the team has called it (as many times).
  virtual void barrier() = 0;
  // This thread's share of [0, n): contiguous, in part order.
  std::size_t begin(std::size_t n) const {
    return n * static_cast<std::size_t>(part()) / static_cast<std::size_t>(parts());
  }
  std::size_t end(std::size_t n) const {
    return n * static_cast<std::size_t>(part() + 1) / static_cast<std::size_t>(parts());
  }
};

// Runs body on every thread at once (one Team, each thread its own part) and
// returns when all are done: for loops of short passes that would otherwise
// pay a parallel_for hand-off per pass. With `parallel` false, or one thread,
// body runs inline as a team of one.
void parallel_team(bool parallel, const std::function<void(Team&)>& body);

}  // namespace swish
