// Backward Euler for the coupled system: see implicit_euler.hpp.

#include "engine/integrators/implicit_euler.hpp"

#include <cmath>

#include "engine/contacts/implicit_holds.hpp"
#include "engine/contacts/net_contacts.hpp"
#include "engine/derivative.hpp"
#include "engine/effects/spring_pass.hpp"
#include "engine/parallel.hpp"

namespace swish {

namespace {

// Per spring, with d = x_i - x_j, l = |d|, u = d / l and c = max(0, 1 - L0/l):
//   df_i/dx_i = -ks (c (I - u u^T) + u u^T)   (c clamped at 0 keeps it definite
//   for compressed springs, as Choi & Ko 2002 suggest), df_i/dv_i = -kd u u^T,
// so -h D_s - h^2 K_s = alpha u u^T + beta I with beta = h^2 ks c and
// alpha = h kd + h^2 ks - beta. Also adds h^2 K v0 to rhs.
void spring_blocks(const Model& m, const LinearTerms& terms, const State& s, double h, ImplicitBuffers& b) {
  const auto total = static_cast<Eigen::Index>(m.n_springs());
  b.spring_block.resize(static_cast<std::size_t>(total));
  b.spring_y.resize(3, total);
  Eigen::Index offset = 0;
  for (int kind = 0; kind < kSpringKinds; ++kind) {
    const SpringSet& set = m.springs[kind];
    const double ks = terms.stiffness_n_m[kind], kd = terms.damper_n_s_m[kind];
    parallel_for(set.size(), [&](std::size_t begin, std::size_t end) {
      for (std::size_t k = begin; k < end; ++k) {
        const Eigen::Index n = offset + static_cast<Eigen::Index>(k);
        const Eigen::Index i = set.i[k], j = set.j[k];
        const Eigen::Vector3d d = s.x.col(i) - s.x.col(j);
        const double l = d.norm();
        SpringBlock& block = b.spring_block[static_cast<std::size_t>(n)];
        if (!(l > 0.0) || (ks == 0.0 && kd == 0.0)) {
          block = {};
          b.spring_y.col(n).setZero();
          continue;
        }
        const Eigen::Vector3d u = d / l;
        const double c = std::max(0.0, 1.0 - set.rest_m[k] / l);
        const double beta = h * h * ks * c;
        block = {{static_cast<BlockReal>(u.x()), static_cast<BlockReal>(u.y()), static_cast<BlockReal>(u.z())},
                 static_cast<BlockReal>(h * kd + h * h * ks - beta),
                 static_cast<BlockReal>(beta)};
        // h^2 K_s dv with K_s dv = -ks (c dv + (1 - c) u (u.dv)).
        const Eigen::Vector3d dv = s.v.col(i) - s.v.col(j);
        b.spring_y.col(n) = (-h * h * ks) * (c * dv + (1.0 - c) * u.dot(dv) * u);
      }
    });
    offset += static_cast<Eigen::Index>(set.size());
  }
  gather_spring_values(m, b.spring_y, b.system.rhs);
}

// Copies each spring's block into the adjacency order, so that the matvec
// and the preconditioner read them in one stream per particle.
void spread_blocks(const Model& m, ImplicitBuffers& b) {
  b.system.adj_block.resize(m.adjacency.size());
  parallel_for(static_cast<std::size_t>(m.n_particles()), [&](std::size_t begin, std::size_t end) {
    for (auto e = static_cast<std::size_t>(m.adjacency_start[begin]);
         e < static_cast<std::size_t>(m.adjacency_start[end]); ++e)
      b.system.adj_block[e] = b.spring_block[static_cast<std::size_t>(m.adjacency[e] >> 1)];
  });
}

// Whether the solved step would move the net too far for its own
// linearisation: some spring's end-to-end vector changing over the step, by
// |dd| = h |v1_i - v1_j| with v1 = v + dv, by more than `fraction` of its rest
// length. The springs and dampers were linearised where the step began, along
// the springs' directions then; once the ends move by a good part of the
// spring's length relative to each other, the direction has turned and the
// linear forces are nothing like the real ones (a flat net's strings have no
// stiffness across them at rest), and the step overshoots. A spring of rest
// length zero is left out: its stiffness is linear in d (-ks d), and measured
// by its own length it would halve every step it moves.
bool moves_too_far(const Model& m, const State& s, double h, const ImplicitBuffers& b, double fraction) {
  const double* DV = b.system.dv.data();
  const double* V = s.v.data();
  const double f2 = fraction * fraction / (h * h);
  for (const SpringSet& set : m.springs)
    for (std::size_t k = 0; k < set.size(); ++k) {
      const double rest = set.rest_m[k];
      if (!(rest > 0.0)) continue;
      const Eigen::Index i = set.i[k], j = set.j[k];
      double d2 = 0.0;
      for (int c = 0; c < 3; ++c) {
        const double d = V[3 * i + c] + DV[3 * i + c] - V[3 * j + c] - DV[3 * j + c];
        d2 += d * d;
      }
      if (d2 > f2 * rest * rest) return true;
    }
  return false;
}

// A step whose springs would move by more than this fraction of their rest
// length is taken as two half steps instead (at most kMaxSplits halvings).
// On the through-the-net grid (tools/through), 0.5 left one heavy ball on
// light knots gaining energy at dt 4 ms (the monitor stopped it), 0.3 none,
// and no ordinary scene comes near either.
constexpr double kSplitMotion = 0.3;

// The solve's first guess: the last two steps' solutions extrapolated,
// 2 dv_n - dv_(n-1), where both were steps of this length with these
// unknowns; else the last solution as it is. (The solver scales the guess
// by what lowers its energy, never below zero: pcg.cpp.) Over a smooth
// stretch the extrapolation's error is the second difference: on the
// basket at 1 ms it took 18% fewer CG iterations than the last solution.
void first_guess(ImplicitSystem& sys, double h, Eigen::Index n_all) {
  const bool extrapolate =
      sys.dv.cols() == n_all && sys.dv_before.cols() == n_all && sys.h_dv == h && sys.h_before == h;
  if (sys.dv.cols() == n_all) {
    if (extrapolate) {
      sys.dv_before = 2.0 * sys.dv - sys.dv_before;
      sys.dv.swap(sys.dv_before);
    } else {
      sys.dv_before = sys.dv;
    }
  } else {
    sys.dv_before.resize(3, 0);
  }
  sys.h_before = sys.dv.cols() == n_all ? sys.h_dv : 0.0;
}
constexpr int kMaxSplits = 8;

void step_once(const Model& m, State& s, double h, ImplicitBuffers& b, Profile& prof, int splits) {
  ++prof.derivative_evaluations;
  accumulate_forces(m, s, b.forces, prof);
  const Eigen::Index np = s.x.cols(), nb = s.bx.cols();
  const auto n_all = static_cast<std::size_t>(np + nb);
  // The effects' linear parts: springs and dampers as blocks, -c v (air
  // drag, wind) as one diagonal term of the solve.
  const LinearTerms terms = linear_terms(m);
  const double drag = h * terms.drag_n_s_m;
  ImplicitSystem& sys = b.system;

  // Right-hand side h f0 + h^2 K v0 for the knots, h f0 for the balls, and the contacts' share.
  sys.rhs.resize(3, np + nb);
  sys.rhs.leftCols(np) = h * b.forces.f;
  sys.rhs.rightCols(nb) = h * b.forces.bf;
  spring_blocks(m, terms, s, h, b);
  spread_blocks(m, b);
  if (b.longest_edge_m < 0.0) b.longest_edge_m = longest_net_edge(m);
  gather_contacts(m, s, h, b.forces, b.longest_edge_m, sys, n_all);
  first_guess(sys, h, static_cast<Eigen::Index>(n_all));
  const std::vector<double> impulse = solve_with_holds(m, s, sys, b.pcg, drag, n_all, prof);
  sys.h_dv = h;

  if (splits < kMaxSplits && terms.stiffness && moves_too_far(m, s, h, b, kSplitMotion)) {
    // Nothing of s has changed yet: take the step as two halves.
    ++prof.split_steps;
    sys.dv.setZero();
    sys.h_dv = 0.0;
    step_once(m, s, 0.5 * h, b, prof, splits + 1);
    step_once(m, s, 0.5 * h, b, prof, splits + 1);
    return;
  }
  s.v += sys.dv.leftCols(np);
  s.bv += sys.dv.rightCols(nb);
  if (contact_friction(m, s, sys, b.support, impulse)) reaction_through_system(m, s, sys, b.pcg, drag, prof);
  s.x += h * s.v;
  for (Eigen::Index i = 0; i < nb; ++i) {
    const Throw& t = m.throws[static_cast<std::size_t>(i)];
    s.bw.col(i) += h * b.forces.btau.col(i) / ball_inertia(t.mass_kg, t.radius_m);
  }
  s.bx += h * s.bv;
  rotate_orientations(s, h);
}

}  // namespace

void implicit_euler(const Model& m, State& s, double h, ImplicitBuffers& b, Profile& prof) {
  step_once(m, s, h, b, prof, 0);
}

}  // namespace swish
