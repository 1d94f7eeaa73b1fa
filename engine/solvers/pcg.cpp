#include "engine/solvers/pcg.hpp"

#include <algorithm>

#include "engine/parallel.hpp"

namespace swish {

namespace {

// y = A x for A = M + h c_drag I + sum_s A_s over (i,i), (j,j), -(i,j), -(j,i)
// on the knots, (m_b + h c_drag) I on the balls, plus the contacts' rows.
// Pinned rows are left to the filter.
void apply_system(const Model& m, const ImplicitSystem& b, PcgWorkspace& w, double diag_drag, const Eigen::Matrix3Xd& x,
                  Eigen::Matrix3Xd& y) {
  y.resize(3, x.cols());
  const double* X = x.data();
  double* out = y.data();
  const auto np = static_cast<std::size_t>(m.n_particles());
  parallel_for(
      np,
      [&](std::size_t begin, std::size_t end) {
        for (std::size_t p = begin; p < end; ++p)
          apply_row(m, b, m.mass_kg[static_cast<Eigen::Index>(p)] + diag_drag, p, X + 3 * p, column_reader(X),
                    out + 3 * p);
      },
      1024);
  for (auto p = np; p < static_cast<std::size_t>(x.cols()); ++p)
    for (int c = 0; c < 3; ++c) out[3 * p + c] = ball_diag(m, p - np, diag_drag) * X[3 * p + c];
  if (b.contacts.empty()) return;
  std::vector<double>& sv = w.contact_s;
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

void precondition(const PcgWorkspace& w, const Eigen::Matrix3Xd& r, Eigen::Matrix3Xd& z) {
  parallel_for(
      static_cast<std::size_t>(r.cols()),
      [&](std::size_t begin, std::size_t end) {
        for (std::size_t p = begin; p < end; ++p) apply_block(w.precond[p], r.data() + 3 * p, z.data() + 3 * p);
      },
      2048);
}

// The inverse of a symmetric positive definite 3 x 3 block, by cofactors.
std::array<double, 6> invert_block(double xx, double yy, double zz, double xy, double xz, double yz) {
  const double c00 = yy * zz - yz * yz, c01 = xz * yz - xy * zz, c02 = xy * yz - xz * yy;
  const double inv_det = 1.0 / (xx * c00 + xy * c01 + xz * c02);
  return {c00 * inv_det, (xx * zz - xz * xz) * inv_det, (xx * yy - xy * xy) * inv_det, c01 * inv_det,
          c02 * inv_det, (xy * xz - xx * yz) * inv_det};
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

// Reductions (dot products) are summed over fixed blocks of particles, then
// over the blocks in order (the balls last, as one more block): the same
// sums whatever the thread count.
constexpr std::size_t kBlock = 512;

}  // namespace

// Block-Jacobi: per particle (and ball) the inverse of its 3 x 3 diagonal
// block of A, gathered over its springs and contacts (symmetric, so six
// numbers each way).
void build_preconditioner(const Model& m, const ImplicitSystem& b, PcgWorkspace& w, double diag_drag,
                          std::size_t n_all) {
  const auto np = static_cast<std::size_t>(m.n_particles());
  w.precond.resize(n_all);
  auto add_contacts = [&](std::size_t p, double* a) {
    for (auto e = static_cast<std::size_t>(b.contact_start[p]); e < static_cast<std::size_t>(b.contact_start[p + 1]);
         ++e) {
      const auto [c, k] = b.contact_entry[e];
      if (!b.contact_on[static_cast<std::size_t>(c)]) continue;
      const ContactRecord& ct = b.contacts[static_cast<std::size_t>(c)];
      const double wk = k < 0 ? 1.0 : ct.w[static_cast<std::size_t>(k)];
      const double g = b.contact_c[static_cast<std::size_t>(c)] * wk * wk;
      const Eigen::Vector3d& n = ct.normal;
      a[0] += g * n.x() * n.x();
      a[1] += g * n.y() * n.y();
      a[2] += g * n.z() * n.z();
      a[3] += g * n.x() * n.y();
      a[4] += g * n.x() * n.z();
      a[5] += g * n.y() * n.z();
    }
  };
  parallel_for(
      np,
      [&](std::size_t begin, std::size_t end) {
        for (std::size_t p = begin; p < end; ++p) {
          const auto pi = static_cast<Eigen::Index>(p);
          if (m.inv_mass[pi] == 0.0) {
            w.precond[p].fill(0.0);
            continue;
          }
          const double d = m.mass_kg[pi] + diag_drag;
          double a[6] = {d, d, d, 0.0, 0.0, 0.0};
          for (auto e = static_cast<std::size_t>(m.adjacency_start[p]);
               e < static_cast<std::size_t>(m.adjacency_start[p + 1]); ++e) {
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
          w.precond[p] = invert_block(a[0], a[1], a[2], a[3], a[4], a[5]);
        }
      },
      1024);
  for (std::size_t p = np; p < n_all; ++p) {
    const double d = ball_diag(m, p - np, diag_drag);
    double a[6] = {d, d, d, 0.0, 0.0, 0.0};
    add_contacts(p, a);
    w.precond[p] = invert_block(a[0], a[1], a[2], a[3], a[4], a[5]);
  }
}

namespace {

// Where the iterations start from: r.z and r.r of the first residual, and
// the r.r at which they stop.
struct PcgStart {
  double rz, rr, target;
};

// The start: the last solution y (filtered) scaled by the s that minimises
// the solve's energy 1/2 x.Ax - b.x along it, and never below zero. A plain
// warm start lets a truncated solve (a few iterations) feed energy into the
// net step after step; the scaled one starts no worse than zero, and as
// close as the plain one when the answer changes slowly.
PcgStart warm_start(const Model& m, ImplicitSystem& b, PcgWorkspace& w, double drag) {
  const Eigen::Index n_all = b.rhs.cols();
  w.r.resize(3, n_all);
  w.q.resize(3, n_all);
  w.z.resize(3, n_all);
  if (b.dv.cols() != n_all) b.dv.setZero(3, n_all);
  w.z = b.rhs;
  filter(m, w.z);
  const double norm_b = w.z.squaredNorm();
  filter(m, b.dv);
  w.r = b.rhs;
  filter(m, w.r);
  apply_system(m, b, w, drag, b.dv, w.q);
  filter(m, w.q);
  const double yay = (b.dv.array() * w.q.array()).sum(), yr = (b.dv.array() * w.r.array()).sum();
  const double scale = (yay > 0.0 && yr > 0.0) ? yr / yay : 0.0;
  b.dv *= scale;
  w.r -= scale * w.q;
  precondition(w, w.r, w.z);
  filter(m, w.z);
  return {(w.r.array() * w.z.array()).sum(), w.r.squaredNorm(),
          m.cg_tolerance * m.cg_tolerance * std::max(norm_b, 1e-300)};
}

// One thread's share of the iterations: a fixed range of particle blocks,
// and for the team's first thread the balls too (as one more block).
class PcgThread {
 public:
  PcgThread(const Model& m, ImplicitSystem& b, PcgWorkspace& w, double drag, const Team& team, std::size_t blocks)
      : m_(m),
        b_(b),
        w_(w),
        drag_(drag),
        np_(static_cast<std::size_t>(m.n_particles())),
        n_cols_(static_cast<std::size_t>(b.rhs.cols())),
        nc_(b.contacts.size()),
        blocks_(blocks),
        b0_(team.begin(blocks)),
        b1_(team.end(blocks)),
        first_(team.part() == 0),
        sv_(w.contact_s.data() + nc_ * static_cast<std::size_t>(team.part())) {}

  bool first() const { return first_; }

  // Pass 1: iteration `it`'s direction p = z + beta p' (formed where it is
  // read, for the particle and its spring and contact neighbours, so it
  // needs no pass of its own), q = A p, and p.q per block.
  void direction_and_product(int it, double beta) {
    const double* last = (it % 2 == 0 ? w_.p : w_.p_next).data();
    double* next = (it % 2 == 0 ? w_.p_next : w_.p).data();
    const double* Z = w_.z.data();
    const auto direction = [&](std::size_t o, double* d) {
      d[0] = Z[3 * o] + beta * last[3 * o];
      d[1] = Z[3 * o + 1] + beta * last[3 * o + 1];
      d[2] = Z[3 * o + 2] + beta * last[3 * o + 2];
    };
    // Every thread forms J_c p for every contact (a few), from z and p'.
    for (std::size_t c = 0; c < nc_; ++c) sv_[c] = b_.contact_on[c] ? contact_j(b_, c, np_, direction) : 0.0;
    auto row_pq = [&](std::size_t p, double diag, bool knot) {
      double* d = next + 3 * p;
      direction(p, d);
      double* q = w_.q.data() + 3 * p;
      if (knot)
        apply_row(m_, b_, diag, p, d, direction, q);
      else
        for (int c = 0; c < 3; ++c) q[c] = diag * d[c];
      if (nc_ > 0) add_contact_rows(b_, p, sv_, q);
      if (knot) filter_one(m_, p, q);
      return d[0] * q[0] + d[1] * q[1] + d[2] * q[2];
    };
    for (std::size_t blk = b0_; blk < b1_; ++blk) {
      double acc = 0.0;
      for (std::size_t p = blk * kBlock, pe = std::min(np_, p + kBlock); p < pe; ++p)
        acc += row_pq(p, m_.mass_kg[static_cast<Eigen::Index>(p)] + drag_, true);
      w_.partial_pq[blk] = acc;
    }
    if (first_) {
      double acc = 0.0;
      for (std::size_t p = np_; p < n_cols_; ++p) acc += row_pq(p, ball_diag(m_, p - np_, drag_), false);
      w_.partial_pq[blocks_] = acc;
    }
  }

  // Pass 2: dv += alpha p, r -= alpha q, z = S P r, and r.z, r.r per block.
  void update(int it, double alpha) {
    const double* next = (it % 2 == 0 ? w_.p_next : w_.p).data();
    auto row_update = [&](std::size_t p, bool knot, double& acc_rz, double& acc_rr) {
      double* r = w_.r.data() + 3 * p;
      const double* q = w_.q.data() + 3 * p;
      const double* d = next + 3 * p;
      for (int c = 0; c < 3; ++c) {
        b_.dv.data()[3 * p + c] += alpha * d[c];
        r[c] -= alpha * q[c];
      }
      double* z = w_.z.data() + 3 * p;
      apply_block(w_.precond[p], r, z);
      if (knot) filter_one(m_, p, z);
      for (int c = 0; c < 3; ++c) {
        acc_rz += r[c] * z[c];
        acc_rr += r[c] * r[c];
      }
    };
    for (std::size_t blk = b0_; blk < b1_; ++blk) {
      double acc_rz = 0.0, acc_rr = 0.0;
      for (std::size_t p = blk * kBlock, pe = std::min(np_, p + kBlock); p < pe; ++p)
        row_update(p, true, acc_rz, acc_rr);
      w_.partial[blk] = {acc_rz, acc_rr};
    }
    if (first_) {
      double acc_rz = 0.0, acc_rr = 0.0;
      for (std::size_t p = np_; p < n_cols_; ++p) row_update(p, false, acc_rz, acc_rr);
      w_.partial[blocks_] = {acc_rz, acc_rr};
    }
  }

 private:
  const Model& m_;
  ImplicitSystem& b_;
  PcgWorkspace& w_;
  const double drag_;
  const std::size_t np_, n_cols_, nc_, blocks_, b0_, b1_;
  const bool first_;
  double* const sv_;  // this thread's J_c p per contact
};

}  // namespace

// Baraff & Witkin's modified PCG with pinned knots filtered out, started
// from the last solution scaled (warm_start). The iterations run as one
// team of threads, each owning a fixed range of particle blocks (the first
// also the balls), in two passes between barriers (PcgThread). Every thread
// sums the blocks' partial dot products in block order, so all take the
// same decisions and the result does not depend on the thread count.
void solve_filtered(const Model& m, ImplicitSystem& b, PcgWorkspace& w, double drag, Profile& prof) {
  const PcgStart start = warm_start(m, b, w, drag);
  const auto np = static_cast<std::size_t>(m.n_particles());
  const std::size_t blocks = (np + kBlock - 1) / kBlock;
  w.p.setZero(3, b.rhs.cols());
  w.p_next.resize(3, b.rhs.cols());
  w.partial_pq.assign(blocks + 1, 0.0);
  w.partial.assign(blocks + 1, {0.0, 0.0});
  w.contact_s.assign(b.contacts.size() * static_cast<std::size_t>(std::max(1, thread_count())), 0.0);
  int iterations = 0;
  parallel_team(np >= 2048, [&](Team& team) {
    PcgThread thread(m, b, w, drag, team, blocks);
    double rz = start.rz, rr = start.rr, beta = 0.0;
    int it = 0;
    for (; it < m.cg_max_iterations && rr > start.target; ++it) {
      thread.direction_and_product(it, beta);
      team.barrier();
      double pq = 0.0;
      for (const double part : w.partial_pq) pq += part;
      if (!(pq > 0.0)) break;
      thread.update(it, rz / pq);
      team.barrier();
      double sum_rz = 0.0, sum_rr = 0.0;
      for (const auto& part : w.partial) {
        sum_rz += part[0];
        sum_rr += part[1];
      }
      beta = sum_rz / rz;
      rz = sum_rz;
      rr = sum_rr;
    }
    if (thread.first()) iterations = it;
  });
  prof.cg_iterations += iterations;
}

}  // namespace swish
