// Backward Euler for the coupled system: see implicit_euler.hpp.

#include <array>
#include <cmath>

#include "engine/contact_response.hpp"
#include "engine/effects/spring_pass.hpp"
#include "engine/integrators/implicit_euler.hpp"
#include "engine/derivative.hpp"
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
  gather_spring_values(m, b.spring_y, b.rhs);
}

// Copies each spring's block into the adjacency order, so that the matvec
// and the preconditioner read them in one stream per particle.
void spread_blocks(const Model& m, ImplicitBuffers& b) {
  b.adj_block.resize(m.adjacency.size());
  parallel_for(static_cast<std::size_t>(m.n_particles()), [&](std::size_t begin, std::size_t end) {
    for (auto e = static_cast<std::size_t>(m.adjacency_start[begin]); e < static_cast<std::size_t>(m.adjacency_start[end]); ++e)
      b.adj_block[e] = b.spring_block[static_cast<std::size_t>(m.adjacency[e] >> 1)];
  });
}

// (A x)_p = (m_p + h c_drag) x_p + sum over p's springs of A_s (x_p - x_o),
// o the spring's other end; own is x_p, other(o) gives x_o.
template <typename Other>
inline void apply_row(const Model& m, const ImplicitBuffers& b, double diag, std::size_t p, const double* own,
                      Other other, double* y) {
  y[0] = diag * own[0];
  y[1] = diag * own[1];
  y[2] = diag * own[2];
  const auto e1 = static_cast<std::size_t>(m.adjacency_start[p + 1]);
  for (auto e = static_cast<std::size_t>(m.adjacency_start[p]); e < e1; ++e) {
    double xo[3];
    other(static_cast<std::size_t>(m.adjacency_other[e]), xo);
    const SpringBlock& a = b.adj_block[e];
    const double dx = own[0] - xo[0], dy = own[1] - xo[1], dz = own[2] - xo[2];
    const double u0 = a.u[0], u1 = a.u[1], u2 = a.u[2], be = a.beta;
    const double au = static_cast<double>(a.alpha) * (u0 * dx + u1 * dy + u2 * dz);
    y[0] += au * u0 + be * dx;
    y[1] += au * u1 + be * dy;
    y[2] += au * u2 + be * dz;
  }
}

// A contact's row is kappa times its effective mass: stiff enough that the
// ball's approach left after the solve is about a hundredth of what it was
// (what is left the collision stage takes out), soft enough that the CG
// needs tens of iterations more, not hundreds (kappa 1000: 3 times the
// iterations of 100 on the long rest).
constexpr double kContactStiffness = 100.0;
// Solves per step at most, while the set of contacts that push changes.
constexpr int kContactPasses = 3;
// A contact let go is taken back when the new velocities close it faster
// than its target by more than this.
constexpr double kBreakTolerance_m_s = 1e-4;

// J_c x = n . (x_ball - sum_k w_k x_k) for contact c, column o of x read by read(o, out).
template <typename Read>
inline double contact_j(const ImplicitBuffers& b, std::size_t c, std::size_t np, Read read) {
  const NetContact& ct = b.contacts[c];
  const double n0 = ct.normal.x(), n1 = ct.normal.y(), n2 = ct.normal.z();
  double x[3];
  read(np + static_cast<std::size_t>(ct.ball), x);
  double s = n0 * x[0] + n1 * x[1] + n2 * x[2];
  for (int k = 0; k < ct.n; ++k) {
    read(static_cast<std::size_t>(ct.knot[static_cast<std::size_t>(k)]), x);
    s -= ct.w[static_cast<std::size_t>(k)] * (n0 * x[0] + n1 * x[1] + n2 * x[2]);
  }
  return s;
}

// Adds row p's share of sum_c C_c J_c^T s_c (s_c = J_c x, given per contact).
inline void add_contact_rows(const ImplicitBuffers& b, std::size_t p, const double* s_of, double* y) {
  for (auto e = static_cast<std::size_t>(b.contact_start[p]); e < static_cast<std::size_t>(b.contact_start[p + 1]); ++e) {
    const auto [c, k] = b.contact_entry[e];
    if (!b.contact_on[static_cast<std::size_t>(c)]) continue;
    const NetContact& ct = b.contacts[static_cast<std::size_t>(c)];
    const double coef = b.contact_c[static_cast<std::size_t>(c)] * s_of[c] *
                        (k < 0 ? 1.0 : -ct.w[static_cast<std::size_t>(k)]);
    y[0] += coef * ct.normal.x();
    y[1] += coef * ct.normal.y();
    y[2] += coef * ct.normal.z();
  }
}

inline auto column_reader(const double* X) {
  return [X](std::size_t o, double* xo) {
    xo[0] = X[3 * o];
    xo[1] = X[3 * o + 1];
    xo[2] = X[3 * o + 2];
  };
}

double ball_diag(const Model& m, std::size_t ball, double drag) { return m.throws[ball].mass_kg + drag; }

// y = A x for A = M + h c_drag I + sum_s A_s over (i,i), (j,j), -(i,j), -(j,i)
// on the knots, (m_b + h c_drag) I on the balls, plus the contacts' rows.
// Pinned rows are left to the filter.
void apply_system(const Model& m, ImplicitBuffers& b, double diag_drag, const Eigen::Matrix3Xd& x,
                  Eigen::Matrix3Xd& y) {
  y.resize(3, x.cols());
  const double* X = x.data();
  double* out = y.data();
  const auto np = static_cast<std::size_t>(m.n_particles());
  parallel_for(np, [&](std::size_t begin, std::size_t end) {
    for (std::size_t p = begin; p < end; ++p)
      apply_row(m, b, m.mass_kg[static_cast<Eigen::Index>(p)] + diag_drag, p, X + 3 * p, column_reader(X), out + 3 * p);
  }, 1024);
  for (auto p = np; p < static_cast<std::size_t>(x.cols()); ++p)
    for (int c = 0; c < 3; ++c) out[3 * p + c] = ball_diag(m, p - np, diag_drag) * X[3 * p + c];
  if (b.contacts.empty()) return;
  std::vector<double>& sv = b.contact_s;
  sv.resize(b.contacts.size());
  for (std::size_t c = 0; c < b.contacts.size(); ++c) sv[c] = contact_j(b, c, np, column_reader(X));
  for (std::size_t p = 0; p < static_cast<std::size_t>(x.cols()); ++p) add_contact_rows(b, p, sv.data(), out + 3 * p);
}

// z = P r for one particle's symmetric 3 x 3 block (xx, yy, zz, xy, xz, yz).
inline void apply_block(const std::array<double, 6>& a, const double* r, double* z) {
  z[0] = a[0] * r[0] + a[3] * r[1] + a[4] * r[2];
  z[1] = a[3] * r[0] + a[1] * r[1] + a[5] * r[2];
  z[2] = a[4] * r[0] + a[5] * r[1] + a[2] * r[2];
}

void precondition(const ImplicitBuffers& b, const Eigen::Matrix3Xd& r, Eigen::Matrix3Xd& z) {
  parallel_for(static_cast<std::size_t>(r.cols()), [&](std::size_t begin, std::size_t end) {
    for (std::size_t p = begin; p < end; ++p) apply_block(b.precond[p], r.data() + 3 * p, z.data() + 3 * p);
  }, 2048);
}

// The inverse of a symmetric positive definite 3 x 3 block, by cofactors.
std::array<double, 6> invert_block(double xx, double yy, double zz, double xy, double xz, double yz) {
  const double c00 = yy * zz - yz * yz, c01 = xz * yz - xy * zz, c02 = xy * yz - xz * yy;
  const double inv_det = 1.0 / (xx * c00 + xy * c01 + xz * c02);
  return {c00 * inv_det, (xx * zz - xz * xz) * inv_det, (xx * yy - xy * xy) * inv_det,
          c01 * inv_det, c02 * inv_det, (xy * xz - xx * yz) * inv_det};
}

// Block-Jacobi: per particle (and ball) the inverse of its 3 x 3 diagonal
// block of A, gathered over its springs and contacts (symmetric, so six
// numbers each way).
void build_preconditioner(const Model& m, ImplicitBuffers& b, double diag_drag, std::size_t n_all) {
  const auto np = static_cast<std::size_t>(m.n_particles());
  b.precond.resize(n_all);
  auto add_contacts = [&](std::size_t p, double* a) {
    for (auto e = static_cast<std::size_t>(b.contact_start[p]); e < static_cast<std::size_t>(b.contact_start[p + 1]); ++e) {
      const auto [c, k] = b.contact_entry[e];
      if (!b.contact_on[static_cast<std::size_t>(c)]) continue;
      const NetContact& ct = b.contacts[static_cast<std::size_t>(c)];
      const double w = k < 0 ? 1.0 : ct.w[static_cast<std::size_t>(k)];
      const double g = b.contact_c[static_cast<std::size_t>(c)] * w * w;
      const Eigen::Vector3d& n = ct.normal;
      a[0] += g * n.x() * n.x();
      a[1] += g * n.y() * n.y();
      a[2] += g * n.z() * n.z();
      a[3] += g * n.x() * n.y();
      a[4] += g * n.x() * n.z();
      a[5] += g * n.y() * n.z();
    }
  };
  parallel_for(np, [&](std::size_t begin, std::size_t end) {
    for (std::size_t p = begin; p < end; ++p) {
      const auto pi = static_cast<Eigen::Index>(p);
      if (m.inv_mass[pi] == 0.0) {
        b.precond[p].fill(0.0);
        continue;
      }
      const double d = m.mass_kg[pi] + diag_drag;
      double a[6] = {d, d, d, 0.0, 0.0, 0.0};
      for (auto e = static_cast<std::size_t>(m.adjacency_start[p]); e < static_cast<std::size_t>(m.adjacency_start[p + 1]); ++e) {
        const SpringBlock& s = b.adj_block[e];
        const double u0 = s.u[0], u1 = s.u[1], u2 = s.u[2], al = s.alpha, be = s.beta;
        a[0] += al * u0 * u0 + be;
        a[1] += al * u1 * u1 + be;
        a[2] += al * u2 * u2 + be;
        a[3] += al * u0 * u1;
        a[4] += al * u0 * u2;
        a[5] += al * u1 * u2;
      }
      add_contacts(p, a);
      b.precond[p] = invert_block(a[0], a[1], a[2], a[3], a[4], a[5]);
    }
  }, 1024);
  for (std::size_t p = np; p < n_all; ++p) {
    const double d = ball_diag(m, p - np, diag_drag);
    double a[6] = {d, d, d, 0.0, 0.0, 0.0};
    add_contacts(p, a);
    b.precond[p] = invert_block(a[0], a[1], a[2], a[3], a[4], a[5]);
  }
}

// Baraff & Witkin's filter: pinned particles lose all three components.
// Balls (columns from n_particles on) are never filtered.
void filter(const Model& m, Eigen::Matrix3Xd& v) {
  for (Eigen::Index p = 0; p < m.mass_kg.size(); ++p)
    if (m.inv_mass[p] == 0.0) v.col(p).setZero();
}

inline void filter_one(const Model& m, std::size_t p, double* v) {
  if (m.inv_mass[static_cast<Eigen::Index>(p)] == 0.0) v[0] = v[1] = v[2] = 0.0;
}

// This step's ball-net contacts (net_contacts.hpp), each with its row's
// weight C_c (kappa times the contact's effective mass) and its target:
// close a gap at most to touching, or sink no deeper. Adds
// their share C_c J_c^T (target_c - J_c v0) to the right-hand side.
void gather_contacts(const Model& m, const State& s, double h, ImplicitBuffers& b, std::size_t n_all) {
  if (b.longest_edge_m < 0.0) b.longest_edge_m = longest_net_edge(m);
  // The speeds the step would reach under its forces alone (explicitly): an
  // upper bound on how fast the net can close on a ball in the step.
  const Eigen::Matrix3Xd v_pred = s.v + h * b.forces.f * m.inv_mass.asDiagonal();
  Eigen::Matrix3Xd bv_pred = s.bv;
  for (Eigen::Index i = 0; i < s.bx.cols(); ++i) bv_pred.col(i) += h * b.forces.bf.col(i) / m.throws[static_cast<std::size_t>(i)].mass_kg;
  find_net_contacts(m, s, v_pred, bv_pred, h, b.longest_edge_m, b.contacts);
  const std::size_t nc = b.contacts.size();
  b.contact_c.resize(nc);
  b.contact_target.resize(nc);
  b.contact_on.assign(nc, 0);
  b.contact_start.assign(n_all + 1, 0);
  const auto np = static_cast<std::size_t>(m.n_particles());
  for (const NetContact& ct : b.contacts) {
    ++b.contact_start[np + static_cast<std::size_t>(ct.ball) + 1];
    for (int k = 0; k < ct.n; ++k) ++b.contact_start[static_cast<std::size_t>(ct.knot[static_cast<std::size_t>(k)]) + 1];
  }
  for (std::size_t p = 0; p < n_all; ++p) b.contact_start[p + 1] += b.contact_start[p];
  b.contact_entry.resize(static_cast<std::size_t>(b.contact_start[n_all]));
  std::vector<std::int32_t> fill(b.contact_start.begin(), b.contact_start.end() - 1);
  for (std::size_t c = 0; c < nc; ++c) {
    const NetContact& ct = b.contacts[c];
    const auto ci = static_cast<std::int32_t>(c);
    b.contact_entry[static_cast<std::size_t>(fill[np + static_cast<std::size_t>(ct.ball)]++)] = {ci, -1};
    double w_point = 0.0;
    for (int k = 0; k < ct.n; ++k) {
      const auto p = static_cast<std::size_t>(ct.knot[static_cast<std::size_t>(k)]);
      b.contact_entry[static_cast<std::size_t>(fill[p]++)] = {ci, k};
      const double w = ct.w[static_cast<std::size_t>(k)];
      w_point += w * w * m.inv_mass[static_cast<Eigen::Index>(p)];
    }
    b.contact_c[c] = kContactStiffness / (1.0 / m.throws[static_cast<std::size_t>(ct.ball)].mass_kg + w_point);
    // Sunk in: no deeper (the collision stage's impulses take the depth out;
    // a separating target on several rows of differing normals pushed the
    // ball sideways, off a symmetric net).
    b.contact_target[c] = ct.gap_m >= 0.0 ? -ct.gap_m / h : 0.0;
    if (!ct.active) continue;
    b.contact_on[c] = 1;
    // J v0 is minus the approach speed.
    const double push = b.contact_c[c] * (b.contact_target[c] + ct.approach_m_s);
    b.rhs.col(static_cast<Eigen::Index>(np) + ct.ball) += push * ct.normal;
    for (int k = 0; k < ct.n; ++k)
      b.rhs.col(ct.knot[static_cast<std::size_t>(k)]) -= push * ct.w[static_cast<std::size_t>(k)] * ct.normal;
  }
}

// Reductions (dot products) are summed over fixed blocks of particles, then
// over the blocks in order (the balls last, as one more block): the same
// sums whatever the thread count.
constexpr std::size_t kBlock = 512;

// Baraff & Witkin's modified PCG with pinned knots filtered out, started
// from the last solution scaled (below). The iterations run as one team of
// threads, each owning a fixed range of particle blocks (the first also the
// balls), in two passes between barriers: the new direction p = z + beta p'
// (formed where it is read, for the particle and its spring and contact
// neighbours, so it needs no pass of its own) with q = A p and p.q; then the
// updates of dv, r and z = S P r with r.z and r.r. Every thread sums the
// blocks' partial dot products in block order, so all take the same decisions
// and the result does not depend on the thread count.
void solve_filtered(const Model& m, ImplicitBuffers& b, double drag, Profile& prof) {
  const Eigen::Index n_all = b.rhs.cols();
  const auto np = static_cast<std::size_t>(m.n_particles());
  const auto n_cols = static_cast<std::size_t>(n_all);
  b.r.resize(3, n_all);
  b.q.resize(3, n_all);
  b.z.resize(3, n_all);
  if (b.dv.cols() != n_all) b.dv.setZero(3, n_all);
  b.z = b.rhs;
  filter(m, b.z);
  const double norm_b = b.z.squaredNorm();
  // The start: the last solution y (filtered) scaled by the s that
  // minimises the solve's energy 1/2 x.Ax - b.x along it, and never below
  // zero. A plain warm start lets a truncated solve (a few iterations) feed
  // energy into the net step after step; the scaled one starts no worse than
  // zero, and as close as the plain one when the answer changes slowly.
  filter(m, b.dv);
  b.r = b.rhs;
  filter(m, b.r);
  apply_system(m, b, drag, b.dv, b.q);
  filter(m, b.q);
  const double yay = (b.dv.array() * b.q.array()).sum(), yr = (b.dv.array() * b.r.array()).sum();
  const double scale = (yay > 0.0 && yr > 0.0) ? yr / yay : 0.0;
  b.dv *= scale;
  b.r -= scale * b.q;
  precondition(b, b.r, b.z);
  filter(m, b.z);
  const double rz0 = (b.r.array() * b.z.array()).sum();
  const double rr0 = b.r.squaredNorm();
  const double target = m.cg_tolerance * m.cg_tolerance * std::max(norm_b, 1e-300);
  const std::size_t blocks = (np + kBlock - 1) / kBlock;
  const std::size_t nc = b.contacts.size();
  b.p.setZero(3, n_all);
  b.p_next.resize(3, n_all);
  b.partial_pq.assign(blocks + 1, 0.0);
  b.partial.assign(blocks + 1, {0.0, 0.0});
  b.contact_s.assign(nc * static_cast<std::size_t>(std::max(1, thread_count())), 0.0);
  int iterations = 0;
  parallel_team(np >= 2048, [&](Team& team) {
    const std::size_t b0 = team.begin(blocks), b1 = team.end(blocks);
    const bool first = team.part() == 0;
    double* Q = b.q.data();
    double* R = b.r.data();
    double* Z = b.z.data();
    double* DV = b.dv.data();
    double* sv = b.contact_s.data() + nc * static_cast<std::size_t>(team.part());
    double rz = rz0, rr = rr0, beta = 0.0;
    int it = 0;
    for (; it < m.cg_max_iterations && rr > target; ++it) {
      // This iteration's direction goes to `next`, from `last` (p').
      const double* last = (it % 2 == 0 ? b.p : b.p_next).data();
      double* next = (it % 2 == 0 ? b.p_next : b.p).data();
      const auto direction = [&](std::size_t o, double* d) {
        d[0] = Z[3 * o] + beta * last[3 * o];
        d[1] = Z[3 * o + 1] + beta * last[3 * o + 1];
        d[2] = Z[3 * o + 2] + beta * last[3 * o + 2];
      };
      // Every thread forms J_c p for every contact (a few), from z and p'.
      for (std::size_t c = 0; c < nc; ++c) sv[c] = b.contact_on[c] ? contact_j(b, c, np, direction) : 0.0;
      auto row_pq = [&](std::size_t p, double diag, bool knot) {
        double* d = next + 3 * p;
        direction(p, d);
        double* q = Q + 3 * p;
        if (knot) apply_row(m, b, diag, p, d, direction, q);
        else
          for (int c = 0; c < 3; ++c) q[c] = diag * d[c];
        if (nc > 0) add_contact_rows(b, p, sv, q);
        if (knot) filter_one(m, p, q);
        return d[0] * q[0] + d[1] * q[1] + d[2] * q[2];
      };
      for (std::size_t blk = b0; blk < b1; ++blk) {
        double acc = 0.0;
        for (std::size_t p = blk * kBlock, pe = std::min(np, p + kBlock); p < pe; ++p)
          acc += row_pq(p, m.mass_kg[static_cast<Eigen::Index>(p)] + drag, true);
        b.partial_pq[blk] = acc;
      }
      if (first) {
        double acc = 0.0;
        for (std::size_t p = np; p < n_cols; ++p) acc += row_pq(p, ball_diag(m, p - np, drag), false);
        b.partial_pq[blocks] = acc;
      }
      team.barrier();
      double pq = 0.0;
      for (const double part : b.partial_pq) pq += part;
      if (!(pq > 0.0)) break;
      const double alpha = rz / pq;
      auto row_update = [&](std::size_t p, bool knot, double& acc_rz, double& acc_rr) {
        double* r = R + 3 * p;
        const double* q = Q + 3 * p;
        const double* d = next + 3 * p;
        for (int c = 0; c < 3; ++c) {
          DV[3 * p + c] += alpha * d[c];
          r[c] -= alpha * q[c];
        }
        double* z = Z + 3 * p;
        apply_block(b.precond[p], r, z);
        if (knot) filter_one(m, p, z);
        for (int c = 0; c < 3; ++c) {
          acc_rz += r[c] * z[c];
          acc_rr += r[c] * r[c];
        }
      };
      for (std::size_t blk = b0; blk < b1; ++blk) {
        double acc_rz = 0.0, acc_rr = 0.0;
        for (std::size_t p = blk * kBlock, pe = std::min(np, p + kBlock); p < pe; ++p) row_update(p, true, acc_rz, acc_rr);
        b.partial[blk] = {acc_rz, acc_rr};
      }
      if (first) {
        double acc_rz = 0.0, acc_rr = 0.0;
        for (std::size_t p = np; p < n_cols; ++p) row_update(p, false, acc_rz, acc_rr);
        b.partial[blocks] = {acc_rz, acc_rr};
      }
      team.barrier();
      double sum_rz = 0.0, sum_rr = 0.0;
      for (const auto& part : b.partial) {
        sum_rz += part[0];
        sum_rr += part[1];
      }
      beta = sum_rz / rz;
      rz = sum_rz;
      rr = sum_rr;
    }
    if (first) iterations = it;
  });
  prof.cg_iterations += iterations;
}

// The impulse contact c gave over the step, C_c (target_c - J_c v1), N s
// (positive: it pushed the ball off the net).
double contact_impulse(const ImplicitBuffers& b, std::size_t c, const State& s) {
  const auto np = static_cast<std::size_t>(s.x.cols());
  const double* DV = b.dv.data();
  auto v1 = [&](std::size_t o, double* out) {
    for (int k = 0; k < 3; ++k)
      out[k] = DV[3 * o + k] + (o < np ? s.v(k, static_cast<Eigen::Index>(o)) : s.bv(k, static_cast<Eigen::Index>(o - np)));
  };
  return b.contact_c[c] * (b.contact_target[c] - contact_j(b, c, np, v1));
}

// Friction and rolling resistance at each contact that pushed, from its
// impulse (the collision stage's rules), on the new velocities.
void contact_friction(const Model& m, State& s, ImplicitBuffers& b, const std::vector<double>& impulse) {
  if (!m.has(Effect::kBallSpin)) return;
  for (Eigen::Index ball_index = 0; ball_index < s.bx.cols(); ++ball_index) {
    const BallBody ball = ball_body(m, ball_index);
    b.support.clear();
    for (std::size_t c = 0; c < b.contacts.size(); ++c) {
      const NetContact& ct = b.contacts[c];
      if (ct.ball != ball_index || !b.contact_on[c] || !(impulse[c] > 0.0)) continue;
      Eigen::Vector3d vp = Eigen::Vector3d::Zero();
      double w_point = 0.0, wk[3];
      for (int k = 0; k < ct.n; ++k) {
        const auto i = static_cast<std::size_t>(k);
        vp += ct.w[i] * s.v.col(ct.knot[i]);
        wk[k] = ct.w[i] * m.inv_mass[ct.knot[i]];
        w_point += ct.w[i] * wk[k];
      }
      Eigen::Vector3d j;
      if (!stop_if_it_can(s, ball, ct.normal, vp, w_point, impulse[c], m.ball_friction, m.net_rolling_resistance, &j)) {
        j = friction_impulse(ball, contact_slide(s, ball, ct.normal, vp), w_point, impulse[c], m.ball_friction);
        roll_against(s, ball, ct.normal, m.net_rolling_resistance * ball.radius * impulse[c]);
        apply_ball_impulse(s, ball, ct.normal, j);
      }
      for (int k = 0; k < ct.n; ++k) s.v.col(ct.knot[static_cast<std::size_t>(k)]) -= wk[k] * j;
      b.support.add(ct.knot.data(), wk, ct.n, impulse[c], vp, ct.normal);
    }
    stop_on_net(m, s, ball, b.support);
  }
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
  const double* DV = b.dv.data();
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
constexpr int kMaxSplits = 8;

void step_once(const Model& m, State& s, double h, ImplicitBuffers& b, Profile& prof, int splits);

}  // namespace

void implicit_euler(const Model& m, State& s, double h, ImplicitBuffers& b, Profile& prof) {
  step_once(m, s, h, b, prof, 0);
}

namespace {

void step_once(const Model& m, State& s, double h, ImplicitBuffers& b, Profile& prof, int splits) {
  ++prof.derivative_evaluations;
  accumulate_forces(m, s, b.forces, prof);
  const Eigen::Index np = s.x.cols(), nb = s.bx.cols();
  const auto n_all = static_cast<std::size_t>(np + nb);
  // The effects' linear parts: springs and dampers as blocks, -c v (air
  // drag, wind) as one diagonal term of the solve.
  const LinearTerms terms = linear_terms(m);
  const double drag = h * terms.drag_n_s_m;

  // Right-hand side h f0 + h^2 K v0 for the knots, h f0 for the balls, and the contacts' share.
  b.rhs.resize(3, np + nb);
  b.rhs.leftCols(np) = h * b.forces.f;
  b.rhs.rightCols(nb) = h * b.forces.bf;
  spring_blocks(m, terms, s, h, b);
  spread_blocks(m, b);
  gather_contacts(m, s, h, b, n_all);

  // Contact is one-sided, solved by active sets: a contact that ends up
  // pulling the ball to the net (they were parting) is let go, one let go
  // (or not yet taken) that the new velocities would break is taken back,
  // each with its share of the right-hand side, and the system solved again.
  const std::size_t nc = b.contacts.size();
  std::vector<double> impulse(nc, 0.0);
  auto toggle = [&](std::size_t c, bool on) {
    b.contact_on[c] = on ? 1 : 0;
    const NetContact& ct = b.contacts[c];
    const double push = (on ? 1.0 : -1.0) * b.contact_c[c] * (b.contact_target[c] + ct.approach_m_s);
    b.rhs.col(np + ct.ball) += push * ct.normal;
    for (int k = 0; k < ct.n; ++k)
      b.rhs.col(ct.knot[static_cast<std::size_t>(k)]) -= push * ct.w[static_cast<std::size_t>(k)] * ct.normal;
  };
  for (int pass = 0; pass < kContactPasses; ++pass) {
    // The contacts' rows change the diagonal blocks: rebuilt for each set.
    build_preconditioner(m, b, drag, n_all);
    solve_filtered(m, b, drag, prof);
    int changed = 0;
    for (std::size_t c = 0; c < nc; ++c) {
      // The impulse the contact gives (on), or would need to give (off).
      impulse[c] = contact_impulse(b, c, s);
      const bool pushes = impulse[c] > 0.0;
      if (b.contact_on[c] && !pushes) {
        toggle(c, false);
        ++changed;
      } else if (!b.contact_on[c] && impulse[c] > kBreakTolerance_m_s * b.contact_c[c]) {
        toggle(c, true);
        ++changed;
      }
    }
    if (changed == 0) break;
  }
  if (splits < kMaxSplits && terms.stiffness && moves_too_far(m, s, h, b, kSplitMotion)) {
    // Nothing of s has changed yet: take the step as two halves.
    ++prof.split_steps;
    b.dv.setZero();
    step_once(m, s, 0.5 * h, b, prof, splits + 1);
    step_once(m, s, 0.5 * h, b, prof, splits + 1);
    return;
  }
  s.v += b.dv.leftCols(np);
  s.bv += b.dv.rightCols(nb);
  contact_friction(m, s, b, impulse);
  s.x += h * s.v;
  for (Eigen::Index i = 0; i < nb; ++i) {
    const Throw& t = m.throws[static_cast<std::size_t>(i)];
    s.bw.col(i) += h * b.forces.btau.col(i) / ball_inertia(t.mass_kg, t.radius_m);
  }
  s.bx += h * s.bv;
  rotate_orientations(s, h);
}

}  // namespace

}  // namespace swish
