#include "engine/parallel.hpp"

#include <atomic>
#include <memory>
#include <thread>
#include <vector>

namespace swish {

namespace {

inline void cpu_relax() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#endif
}

// Waits until `word` no longer holds `old`: spins `spins` pauses first (the
// other threads are usually microseconds away), then sleeps in the kernel
// (std::atomic::wait, a futex). A thread that waits for one with no core
// (the machine busy with other work: CTest's other tests, other swish
// processes) so gives its own core up at once, instead of spinning or
// yielding through the other's time slice: with one busy process beside
// it, spinning made the 48 x 48 thread-count test ten times as slow.
template <class T>
void await_change(const std::atomic<T>& word, T old, int spins) {
  for (int k = 0; k < spins; ++k) {
    if (word.load(std::memory_order_acquire) != old) return;
    cpu_relax();
  }
  while (word.load(std::memory_order_acquire) == old) word.wait(old, std::memory_order_acquire);
}

// Spins before sleeping: about 40 us on this machine (a pause is ~30 ns),
// longer than a hand-off or a barrier takes when every thread has a core.
constexpr int kSpins = 1 << 11;

// Workers wait for a job (a generation), run their chunk and count down.
class Pool {
 public:
  explicit Pool(int threads) : parts_(threads) {
    for (int k = 1; k < threads; ++k) workers_.emplace_back([this, k] { work(k); });
  }
  ~Pool() {
    stop_ = true;
    generation_.fetch_add(1);
    generation_.notify_all();
    for (auto& t : workers_) t.join();
  }
  int threads() const { return parts_; }

  void run(std::size_t n, const std::function<void(std::size_t, std::size_t)>& body) {
    body_ = &body;
    n_ = n;
    remaining_.store(parts_ - 1);
    generation_.fetch_add(1);
    generation_.notify_all();
    chunk(0);
    for (int left = remaining_.load(); left > 0; left = remaining_.load()) await_change(remaining_, left, kSpins);
  }

 private:
  void chunk(int k) {
    const std::size_t begin = n_ * static_cast<std::size_t>(k) / static_cast<std::size_t>(parts_);
    const std::size_t end = n_ * static_cast<std::size_t>(k + 1) / static_cast<std::size_t>(parts_);
    if (begin < end) (*body_)(begin, end);
  }
  void work(int k) {
    std::uint64_t seen = 0;
    while (true) {
      await_change(generation_, seen, kSpins);
      seen = generation_.load();
      if (stop_) return;
      chunk(k);
      if (remaining_.fetch_sub(1) == 1) remaining_.notify_one();
    }
  }
  const int parts_;
  std::vector<std::thread> workers_;
  std::atomic<std::uint64_t> generation_{0};
  std::atomic<int> remaining_{0};
  const std::function<void(std::size_t, std::size_t)>* body_ = nullptr;
  std::size_t n_ = 0;
  bool stop_ = false;
};

// A sense-reversing barrier: spins briefly, then sleeps (await_change).
class SpinBarrier {
 public:
  explicit SpinBarrier(int n) : n_(n) {}
  void wait() {
    const unsigned gen = generation_.load(std::memory_order_acquire);
    if (arrived_.fetch_add(1, std::memory_order_acq_rel) == n_ - 1) {
      arrived_.store(0, std::memory_order_relaxed);
      generation_.fetch_add(1, std::memory_order_release);
      generation_.notify_all();
      return;
    }
    await_change(generation_, gen, kSpins);
  }

 private:
  const int n_;
  std::atomic<int> arrived_{0};
  std::atomic<unsigned> generation_{0};
};

class PoolTeam final : public Team {
 public:
  PoolTeam(int part, int parts, SpinBarrier* barrier) : part_(part), parts_(parts), barrier_(barrier) {}
  int part() const override { return part_; }
  int parts() const override { return parts_; }
  void barrier() override {
    if (barrier_ != nullptr) barrier_->wait();
  }

 private:
  int part_, parts_;
  SpinBarrier* barrier_;
};

// Read once: hardware_concurrency() reads /sys on every call (10 us here,
// ten times a parallel_for's whole hand-off, when parallel_team asked it).
int default_threads() {
  static const int n = [] {
    const unsigned hw = std::thread::hardware_concurrency();
    return hw == 0 ? 1 : static_cast<int>(hw);
  }();
  return n;
}

// One pool per calling thread, so that simulations stepped side by side
// (comparison variants) do not share workers.
std::unique_ptr<Pool>& pool() {
  thread_local std::unique_ptr<Pool> p;
  return p;
}

std::atomic<int>& requested() {
  static std::atomic<int> n{default_threads()};
  return n;
}

}  // namespace

void set_thread_count(int n) { requested() = n < 1 ? 1 : n; }

int thread_count() { return requested(); }

void parallel_for(std::size_t n, const std::function<void(std::size_t, std::size_t)>& body, std::size_t grain) {
  const int threads = requested().load();
  if (threads == 1 || n < grain) {
    if (n > 0) body(0, n);
    return;
  }
  if (!pool() || pool()->threads() != threads) pool() = std::make_unique<Pool>(threads);
  pool()->run(n, body);
}

void parallel_team(bool parallel, const std::function<void(Team&)>& body) {
  const int threads = requested().load();
  if (!parallel || threads == 1) {
    PoolTeam solo(0, 1, nullptr);
    body(solo);
    return;
  }
  if (!pool() || pool()->threads() != threads) pool() = std::make_unique<Pool>(threads);
  SpinBarrier barrier(threads);
  pool()->run(static_cast<std::size_t>(threads), [&](std::size_t begin, std::size_t end) {
    for (std::size_t k = begin; k < end; ++k) {
      PoolTeam team(static_cast<int>(k), threads, &barrier);
      body(team);
    }
  });
}

}  // namespace swish
