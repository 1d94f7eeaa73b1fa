#include "engine/effects/spring_pass.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "engine/effects/dampers.hpp"
#include "engine/effects/springs.hpp"
#include "engine/parallel.hpp"

namespace swish {

namespace {

// The laws that are on, fused in one pass over springs [begin, end) of one
// kind that writes each spring's force on its i end to out (3 x n_springs).
// Writing per spring, not per particle, leaves no chain of updates to one
// particle's force between consecutive springs.
template <bool kHooke, bool kDashpot>
void spring_forces(const SpringSet& s, const double* x, const double* v, double* out, std::size_t begin,
                   std::size_t end) {
  const double ks = s.stiffness_n_m, kd = s.damper_n_s_m;
  const std::int32_t* I = s.i.data();
  const std::int32_t* J = s.j.data();
  const double* L = s.rest_m.data();
  for (std::size_t k = begin; k < end; ++k) {
    const std::size_t a = 3 * static_cast<std::size_t>(I[k]), b = 3 * static_cast<std::size_t>(J[k]);
    const double dx = x[a] - x[b], dy = x[a + 1] - x[b + 1], dz = x[a + 2] - x[b + 2];
    const double l2 = dx * dx + dy * dy + dz * dz;
    const double l = std::sqrt(l2);
    const double inv_l = l2 > 0.0 ? 1.0 / l : 0.0;
    double mag = 0.0;  // force on i along d, per unit |d|
    if constexpr (kHooke) mag += hooke_term(ks, l, L[k]);
    if constexpr (kDashpot) {
      const double dvx = v[a] - v[b], dvy = v[a + 1] - v[b + 1], dvz = v[a + 2] - v[b + 2];
      mag += dashpot_term(kd, dvx * dx + dvy * dy + dvz * dz, inv_l);
    }
    mag *= inv_l;
    out[3 * k] = mag * dx;
    out[3 * k + 1] = mag * dy;
    out[3 * k + 2] = mag * dz;
  }
}

// Splits the springs among `parts` threads by their i end's particle range
// (Team::begin/end), as runs of consecutive springs. A thread then computes
// the springs its own gather reads, from the positions it last wrote: fewer
// cache lines move between the cores than with each kind split by index.
void split_springs(const Model& m, int parts, SpringRuns& runs) {
  for (std::size_t k = 0; k < m.springs.size(); ++k) runs.sizes[k] = m.springs[k].size();
  runs.parts = parts;
  runs.of_part.assign(static_cast<std::size_t>(parts), {});
  const std::size_t np = m.n_particles();
  // Part t's first particle is np t / parts (Team::begin); a particle's
  // part is the last whose first is not past it.
  std::vector<std::size_t> first(static_cast<std::size_t>(parts));
  for (std::size_t t = 0; t < first.size(); ++t) first[t] = np * t / first.size();
  auto part_of = [&](std::int32_t p) {
    return static_cast<int>(std::upper_bound(first.begin(), first.end(), static_cast<std::size_t>(p)) - first.begin()) -
           1;
  };
  for (std::size_t kind = 0; kind < m.springs.size(); ++kind) {
    const SpringSet& set = m.springs[kind];
    for (std::size_t k = 0; k < set.size();) {
      const int t = part_of(set.i[k]);
      std::size_t e = k + 1;
      while (e < set.size() && part_of(set.i[e]) == t) ++e;
      runs.of_part[static_cast<std::size_t>(t)].push_back({static_cast<std::uint8_t>(kind), k, e});
      k = e;
    }
  }
}

// Adds each particle's spring forces to f, gathered over its adjacency in a
// fixed order: the same sums whatever the order particles are visited in.
void gather_range(const Model& m, const Eigen::Matrix3Xd& spring_f, Eigen::Matrix3Xd& f, std::size_t begin,
                  std::size_t end) {
  const std::int32_t* start = m.adjacency_start.data();
  const std::int32_t* adj = m.adjacency.data();
  const double* F = spring_f.data();
  double* out = f.data();
  for (std::size_t p = begin; p < end; ++p) {
    double fx = out[3 * p], fy = out[3 * p + 1], fz = out[3 * p + 2];
    for (std::int32_t e = start[p]; e < start[p + 1]; ++e) {
      const std::size_t k = 3 * static_cast<std::size_t>(adj[e] >> 1);
      if (adj[e] & 1) {
        fx -= F[k];
        fy -= F[k + 1];
        fz -= F[k + 2];
      } else {
        fx += F[k];
        fy += F[k + 1];
        fz += F[k + 2];
      }
    }
    out[3 * p] = fx;
    out[3 * p + 1] = fy;
    out[3 * p + 2] = fz;
  }
}

}  // namespace

void gather_spring_values(const Model& m, const Eigen::Matrix3Xd& per_spring, Eigen::Matrix3Xd& per_particle) {
  // Only the particles' columns: implicit Euler's vectors carry the balls after them.
  parallel_for(
      m.n_particles(), [&](std::size_t b, std::size_t e) { gather_range(m, per_spring, per_particle, b, e); }, 1024);
}

void split_spring_pass(const Model& m, int parts, ForceBuffers& buf) {
  buf.spring_f.resize(3, static_cast<Eigen::Index>(m.n_springs()));
  SpringRuns& runs = buf.runs;
  bool same = runs.parts == parts;
  for (std::size_t k = 0; k < m.springs.size(); ++k) same = same && runs.sizes[k] == m.springs[k].size();
  if (!same) split_springs(m, parts, runs);
}

void spring_part(const Model& m, const State& s, bool hooke, bool dashpot, ForceBuffers& buf, int part) {
  std::size_t offset[kSpringKinds + 1] = {0};
  for (std::size_t k = 0; k < m.springs.size(); ++k) offset[k + 1] = offset[k] + m.springs[k].size();
  for (const SpringRuns::Run& r : buf.runs.of_part[static_cast<std::size_t>(part)]) {
    const SpringSet& set = m.springs[r.kind];
    double* out = buf.spring_f.data() + 3 * offset[r.kind];
    if (hooke && dashpot)
      spring_forces<true, true>(set, s.x.data(), s.v.data(), out, r.begin, r.end);
    else if (hooke)
      spring_forces<true, false>(set, s.x.data(), s.v.data(), out, r.begin, r.end);
    else
      spring_forces<false, true>(set, s.x.data(), s.v.data(), out, r.begin, r.end);
  }
}

void gather_spring_range(const Model& m, ForceBuffers& buf, std::size_t begin, std::size_t end) {
  gather_range(m, buf.spring_f, buf.f, begin, end);
}

void count_spring_work(const Model& m, bool hooke, bool dashpot, Profile& profile) {
  for (const SpringSet& set : m.springs) {
    const auto k = static_cast<std::int64_t>(set.size());
    if (hooke) profile.count(Effect::kSprings, k);
    if (dashpot) profile.count(Effect::kDampers, k);
  }
}

void spring_pass(const Model& m, const State& s, bool hooke, bool dashpot, ForceBuffers& buf, Profile& profile) {
  const bool parallel = m.n_springs() >= kParallelSprings;
  split_spring_pass(m, parallel ? thread_count() : 1, buf);
  // One region: each thread its particles' springs, then (after the
  // barrier: a gather reads its boundary's springs from the other side) its
  // particles' gather.
  parallel_team(parallel, [&](Team& team) {
    spring_part(m, s, hooke, dashpot, buf, team.part());
    team.barrier();
    const std::size_t np = m.n_particles();
    gather_range(m, buf.spring_f, buf.f, team.begin(np), team.end(np));
  });
  count_spring_work(m, hooke, dashpot, profile);
}

}  // namespace swish
