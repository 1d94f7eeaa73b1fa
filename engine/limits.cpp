#include "engine/limits.hpp"

#include <unistd.h>

#include <atomic>
#include <cmath>
#include <cstdio>

#include "engine/integrators/integrators.hpp"

namespace swish {

namespace {
std::uint64_t g_budget = 0;  // 0: not set
std::atomic<int> g_stop{0};
static_assert(std::atomic<int>::is_always_lock_free);
}  // namespace

std::uint64_t physical_memory_bytes() {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGESIZE);
  if (pages <= 0 || page <= 0) return std::uint64_t{4} << 30;
  return static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page);
}

std::uint64_t memory_budget_bytes() { return g_budget ? g_budget : physical_memory_bytes() / 4; }

void set_memory_budget_bytes(std::uint64_t bytes) { g_budget = bytes; }

std::string bytes_text(double bytes) {
  const char* unit[] = {"bytes", "KB", "MB", "GB", "TB", "PB", "EB"};
  int u = 0;
  while (bytes >= 1000.0 && u < 6) {
    bytes /= 1000.0;
    ++u;
  }
  char s[48];
  std::snprintf(s, sizeof s, u == 0 ? "%.0f %s" : "%.3g %s", bytes, unit[u]);
  return s;
}

double net_memory_bytes(const NetCounts& c) {
  // Per knot: model and state (position, velocity, rest position, mass,
  // pin), integrator stages, implicit Euler's vectors and diagonal blocks,
  // collision buffers: about 60 doubles. Per spring: the spring set, the
  // builder's pair set, two adjacency entries of the implicit solve and the
  // view's instance: about 200 bytes. Per cell triangle: 12 bytes and its
  // bounds. Counted in doubles so that no product overflows.
  return 480.0 * static_cast<double>(c.knots) + 200.0 * static_cast<double>(c.springs) +
         48.0 * static_cast<double>(c.cells) + 8.0 * static_cast<double>(c.index_rows);
}

namespace {
double evaluations_per_step(const Model& m) {
  const IntegratorInfo info = integrator_info(m.integrator);
  // Implicit Euler: its CG's products besides, a typical count; local-global: an iteration costs about two.
  if (info.kind == IntegratorKind::kImplicitEuler)
    return info.force_evaluations + 1.0 + std::min(m.cg_max_iterations, 20);
  if (info.kind == IntegratorKind::kLocalGlobal) return info.force_evaluations + 2.0 * m.lg_iterations;
  return info.force_evaluations;
}

double elements(const Model& m) {
  double springs = 0.0;
  for (const SpringSet& s : m.springs) springs += static_cast<double>(s.i.size());
  return static_cast<double>(m.n_particles()) + springs + static_cast<double>(m.cells.size()) +
         static_cast<double>(m.throws.size());
}
}  // namespace

double run_work(const Model& m, double seconds) {
  return std::ceil(seconds / m.dt_s) * elements(m) * evaluations_per_step(m);
}

std::string describe_run(const Model& m, double seconds) {
  char s[160];
  std::snprintf(s, sizeof s, "%.3g steps of dt %g s over %g s, on %.3g knots, springs, cells and balls",
                std::ceil(seconds / m.dt_s), m.dt_s, seconds, elements(m));
  return s;
}

void request_stop(int signal_number) { g_stop.store(signal_number, std::memory_order_relaxed); }
int stop_requested() { return g_stop.load(std::memory_order_relaxed); }
void clear_stop_request() { g_stop.store(0); }

}  // namespace swish
