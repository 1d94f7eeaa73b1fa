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
void parallel_for(std::size_t n, const std::function<void(std::size_t, std::size_t)>& body,
                  std::size_t grain = 4096);

}  // namespace swish
