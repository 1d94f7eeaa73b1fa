// The engine's thread pool: every index once, whatever the thread count, and
// a team whose barrier orders its passes (run under TSan in CI).

#include "engine/parallel.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <vector>

namespace swish {
namespace {

TEST(Parallel, ForVisitsEveryIndexOnceWhateverTheThreadCount) {
  for (int threads : {1, 2, 3, 4}) {
    set_thread_count(threads);
    for (std::size_t n : {0u, 1u, 4095u, 4096u, 100000u}) {
      std::vector<int> seen(n, 0);
      parallel_for(n, [&](std::size_t b, std::size_t e) {
        for (std::size_t k = b; k < e; ++k) ++seen[k];
      });
      for (std::size_t k = 0; k < n; ++k) ASSERT_EQ(seen[k], 1) << "n " << n << ", threads " << threads;
    }
  }
  set_thread_count(2);
}

// Each pass reads what the previous pass wrote on other threads: without
// the barrier between them the sums would be wrong (and TSan would say so).
TEST(Parallel, TeamBarrierOrdersPasses) {
  for (int threads : {1, 2, 3}) {
    set_thread_count(threads);
    const std::size_t n = 10000;
    std::vector<double> a(n, 1.0), b(n, 0.0);
    parallel_team(true, [&](Team& team) {
      for (int pass = 0; pass < 20; ++pass) {
        std::vector<double>& from = pass % 2 ? b : a;
        std::vector<double>& to = pass % 2 ? a : b;
        for (std::size_t k = team.begin(n); k < team.end(n); ++k) to[k] = from[(k + 1) % n] + 1.0;
        team.barrier();
      }
    });
    for (std::size_t k = 0; k < n; ++k) ASSERT_EQ(a[k], 21.0) << "threads " << threads;
  }
  set_thread_count(2);
}

}  // namespace
}  // namespace swish
