// Backward Euler for the coupled system: see integrators.hpp.

#include <array>
#include <cmath>

#include "integrators.hpp"
#include "parallel.hpp"

namespace swish {

namespace {

// Per spring, with d = x_i - x_j, l = |d|, u = d / l and c = max(0, 1 - L0/l):
//   df_i/dx_i = -ks (c (I - u u^T) + u u^T)   (c clamped at 0 keeps it definite
//   for compressed springs, as Choi & Ko 2002 suggest), df_i/dv_i = -kd u u^T,
// so -h D_s - h^2 K_s = alpha u u^T + beta I with beta = h^2 ks c and
// alpha = h kd + h^2 ks - beta. Also adds h^2 K v0 to rhs.
void spring_blocks(const Model& m, const State& s, double h, IntegratorBuffers& b) {
  const bool springs = m.has(Effect::kSprings), dampers = m.has(Effect::kDampers);
  const auto total = static_cast<Eigen::Index>(m.n_springs());
  b.spring_block.resize(static_cast<std::size_t>(total));
  b.spring_y.resize(3, total);
  Eigen::Index offset = 0;
  for (const SpringSet& set : m.springs) {
    const double ks = springs ? set.stiffness_n_m : 0.0, kd = dampers ? set.damper_n_s_m : 0.0;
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
void spread_blocks(const Model& m, IntegratorBuffers& b) {
  b.adj_block.resize(m.adjacency.size());
  parallel_for(static_cast<std::size_t>(m.n_particles()), [&](std::size_t begin, std::size_t end) {
    for (auto e = static_cast<std::size_t>(m.adjacency_start[begin]); e < static_cast<std::size_t>(m.adjacency_start[end]); ++e)
      b.adj_block[e] = b.spring_block[static_cast<std::size_t>(m.adjacency[e] >> 1)];
  });
}

// (A x)_p = (m_p + h c_drag) x_p + sum over p's springs of A_s (x_p - x_o),
// o the spring's other end; own is x_p, other(o) gives x_o.
template <typename Other>
inline void apply_row(const Model& m, const IntegratorBuffers& b, double diag, std::size_t p, const double* own,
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

// y = A x for A = M + h c_drag I + sum_s A_s over (i,i), (j,j), -(i,j), -(j,i).
// Pinned rows are left to the filter.
void apply_system(const Model& m, const IntegratorBuffers& b, double diag_drag, const Eigen::Matrix3Xd& x,
                  Eigen::Matrix3Xd& y) {
  y.resize(3, x.cols());
  const double* X = x.data();
  double* out = y.data();
  parallel_for(static_cast<std::size_t>(x.cols()), [&](std::size_t begin, std::size_t end) {
    for (std::size_t p = begin; p < end; ++p)
      apply_row(m, b, m.mass_kg[static_cast<Eigen::Index>(p)] + diag_drag, p, X + 3 * p,
                [X](std::size_t o, double* xo) {
                  xo[0] = X[3 * o];
                  xo[1] = X[3 * o + 1];
                  xo[2] = X[3 * o + 2];
                },
                out + 3 * p);
  }, 1024);
}

// z = P r for one particle's symmetric 3 x 3 block (xx, yy, zz, xy, xz, yz).
inline void apply_block(const std::array<double, 6>& a, const double* r, double* z) {
  z[0] = a[0] * r[0] + a[3] * r[1] + a[4] * r[2];
  z[1] = a[3] * r[0] + a[1] * r[1] + a[5] * r[2];
  z[2] = a[4] * r[0] + a[5] * r[1] + a[2] * r[2];
}

void precondition(const IntegratorBuffers& b, const Eigen::Matrix3Xd& r, Eigen::Matrix3Xd& z) {
  parallel_for(static_cast<std::size_t>(r.cols()), [&](std::size_t begin, std::size_t end) {
    for (std::size_t p = begin; p < end; ++p) apply_block(b.precond[p], r.data() + 3 * p, z.data() + 3 * p);
  }, 2048);
}

// Block-Jacobi: per particle the inverse of its 3 x 3 diagonal block of A,
// gathered over its springs (symmetric, so six numbers each way).
void build_preconditioner(const Model& m, IntegratorBuffers& b, double diag_drag) {
  const auto np = static_cast<std::size_t>(m.n_particles());
  b.precond.resize(np);
  parallel_for(np, [&](std::size_t begin, std::size_t end) {
    for (std::size_t p = begin; p < end; ++p) {
      const auto pi = static_cast<Eigen::Index>(p);
      if (m.inv_mass[pi] == 0.0) {
        b.precond[p].fill(0.0);
        continue;
      }
      const double d = m.mass_kg[pi] + diag_drag;
      double xx = d, yy = d, zz = d, xy = 0.0, xz = 0.0, yz = 0.0;
      for (auto e = static_cast<std::size_t>(m.adjacency_start[p]); e < static_cast<std::size_t>(m.adjacency_start[p + 1]); ++e) {
        const SpringBlock& a = b.adj_block[e];
        const double u0 = a.u[0], u1 = a.u[1], u2 = a.u[2], al = a.alpha, be = a.beta;
        xx += al * u0 * u0 + be;
        yy += al * u1 * u1 + be;
        zz += al * u2 * u2 + be;
        xy += al * u0 * u1;
        xz += al * u0 * u2;
        yz += al * u1 * u2;
      }
      // The inverse by cofactors; the block is positive definite (mass on the diagonal).
      const double c00 = yy * zz - yz * yz, c01 = xz * yz - xy * zz, c02 = xy * yz - xz * yy;
      const double inv_det = 1.0 / (xx * c00 + xy * c01 + xz * c02);
      b.precond[p] = {c00 * inv_det, (xx * zz - xz * xz) * inv_det, (xx * yy - xy * xy) * inv_det,
                      c01 * inv_det, c02 * inv_det, (xy * xz - xx * yz) * inv_det};
    }
  }, 1024);
}

// Baraff & Witkin's filter: pinned particles lose all three components,
// particles held against a ball lose the component along its normal.
void filter(const Model& m, const IntegratorBuffers& b, Eigen::Matrix3Xd& v) {
  for (Eigen::Index p = 0; p < v.cols(); ++p) {
    if (m.inv_mass[p] == 0.0) v.col(p).setZero();
    else if (b.contact_ball[static_cast<std::size_t>(p)] >= 0) {
      const Eigen::Vector3d n = b.contact_n.col(p);
      v.col(p) -= n.dot(v.col(p)) * n;
    }
  }
}

// Knots within a ball's reach are held, along the ball's normal, to the speed
// of the ball's surface in free flight, plus a fraction of their depth per
// step to undo sinking. Sets dv_target (z in Baraff & Witkin) for them.
// Whether a hold is real (the ball pushes, not pulls) is known only after the
// solve, which lets go of the others. Returns how many.
int hold_contact_knots(const Model& m, const State& s, double h, IntegratorBuffers& b) {
  const Eigen::Index np = s.x.cols();
  b.contact_ball.assign(static_cast<std::size_t>(np), -1);
  b.contact_n.setZero(3, np);
  b.dv_target.setZero(3, np);
  if (!m.has(Effect::kBallNet) || s.bx.cols() == 0) return 0;
  int held = 0;
  for (Eigen::Index ball = 0; ball < s.bx.cols(); ++ball) {
    const Throw& t = m.throws[static_cast<std::size_t>(ball)];
    const Eigen::Vector3d c = s.bx.col(ball);
    const Eigen::Vector3d vb = s.bv.col(ball) + h * b.forces.bf.col(ball) / t.mass_kg;
    const double reach = t.radius_m + m.epsilon_m;
    for (Eigen::Index p = 0; p < np; ++p) {
      if (m.inv_mass[p] == 0.0 || b.contact_ball[static_cast<std::size_t>(p)] >= 0) continue;
      const Eigen::Vector3d d = c - s.x.col(p);
      const double d2 = d.squaredNorm();
      if (d2 >= reach * reach || d2 == 0.0) continue;
      const double dist = std::sqrt(d2);
      const Eigen::Vector3d n = d / dist;
      const double depth = t.radius_m - dist;
      // The knot moves on with the ball's surface (n points from knot to ball).
      const double target = vb.dot(n) - (depth > 0.0 ? 0.2 * depth / h : 0.0);
      b.contact_ball[static_cast<std::size_t>(p)] = static_cast<std::int32_t>(ball);
      b.contact_n.col(p) = n;
      b.dv_target.col(p) = (target - s.v.col(p).dot(n)) * n;
      ++held;
    }
  }
  return held;
}

// Reductions (dot products) are summed over fixed blocks of particles, then
// over the blocks in order: the same sums whatever the thread count.
constexpr std::size_t kBlock = 512;

inline void filter_one(const Model& m, const IntegratorBuffers& b, std::size_t p, double* v) {
  if (m.inv_mass[static_cast<Eigen::Index>(p)] == 0.0) {
    v[0] = v[1] = v[2] = 0.0;
  } else if (b.contact_ball[p] >= 0) {
    const double* n = b.contact_n.data() + 3 * p;
    const double d = n[0] * v[0] + n[1] * v[1] + n[2] * v[2];
    v[0] -= d * n[0];
    v[1] -= d * n[1];
    v[2] -= d * n[2];
  }
}

// r -= A dv_target, where dv_target is zero but at the held knots: only
// their rows and their spring neighbours' change.
void subtract_held_rows(const Model& m, IntegratorBuffers& b, double drag) {
  double* R = b.r.data();
  const double* T = b.dv_target.data();
  for (std::size_t p = 0; p < b.contact_ball.size(); ++p) {
    if (b.contact_ball[p] < 0) continue;
    const double* t = T + 3 * p;
    const double d = m.mass_kg[static_cast<Eigen::Index>(p)] + drag;
    for (int c = 0; c < 3; ++c) R[3 * p + c] -= d * t[c];
    for (auto e = static_cast<std::size_t>(m.adjacency_start[p]); e < static_cast<std::size_t>(m.adjacency_start[p + 1]); ++e) {
      // A_s t: into p's row with a minus, into the other end's with a plus.
      const SpringBlock& a = b.adj_block[e];
      const double u0 = a.u[0], u1 = a.u[1], u2 = a.u[2], be = a.beta;
      const double au = static_cast<double>(a.alpha) * (u0 * t[0] + u1 * t[1] + u2 * t[2]);
      const double y[3] = {au * u0 + be * t[0], au * u1 + be * t[1], au * u2 + be * t[2]};
      const auto o = 3 * static_cast<std::size_t>(m.adjacency_other[e]);
      for (int c = 0; c < 3; ++c) {
        R[3 * p + c] -= y[c];
        R[o + c] += y[c];
      }
    }
  }
}

// Baraff & Witkin's modified PCG: dv = dv_target on the held components, the
// system solved on the rest, started from the last solution scaled (below).
// The iterations run as one team of threads, each owning a fixed range of
// particle blocks, in two passes between barriers: the new direction
// p = z + beta p' (formed where it is read, for the particle and its spring
// neighbours, so it needs no pass of its own) with q = A p and p.q; then the
// updates of dv, r and z = S P r with r.z and r.r. Every thread sums the
// blocks' partial dot products in block order, so all take the same decisions
// and the result does not depend on the thread count.
void solve_filtered(const Model& m, IntegratorBuffers& b, double drag, int held, Profile& prof) {
  const Eigen::Index np = b.rhs.cols();
  const auto n = static_cast<std::size_t>(np);
  b.r.resize(3, np);
  b.q.resize(3, np);
  b.z.resize(3, np);
  if (b.dv.cols() != np) b.dv.setZero(3, np);
  b.z = b.rhs;
  filter(m, b, b.z);
  const double norm_b = b.z.squaredNorm();
  // The start: dv_target plus the last solution y (filtered) scaled by the s
  // that minimises the solve's energy 1/2 x.Ax - b.x along it, and never
  // below zero. A plain warm start lets a truncated solve (a few iterations)
  // feed energy into the net step after step; the scaled one starts no
  // worse than zero, and as close as the plain one when the answer changes
  // slowly. r_t = S (b - A dv_target) is the residual at s = 0.
  filter(m, b, b.dv);
  b.r = b.rhs;
  if (held > 0) subtract_held_rows(m, b, drag);
  filter(m, b, b.r);
  apply_system(m, b, drag, b.dv, b.q);
  filter(m, b, b.q);
  const double yay = (b.dv.array() * b.q.array()).sum(), yr = (b.dv.array() * b.r.array()).sum();
  const double scale = (yay > 0.0 && yr > 0.0) ? yr / yay : 0.0;
  b.dv = b.dv_target + scale * b.dv;
  b.r -= scale * b.q;
  precondition(b, b.r, b.z);
  filter(m, b, b.z);
  const double rz0 = (b.r.array() * b.z.array()).sum();
  const double rr0 = b.r.squaredNorm();
  const double target = m.cg_tolerance * m.cg_tolerance * std::max(norm_b, 1e-300);
  const std::size_t blocks = (n + kBlock - 1) / kBlock;
  b.p.setZero(3, np);
  b.p_next.resize(3, np);
  b.partial_pq.assign(blocks, 0.0);
  b.partial.assign(blocks, {0.0, 0.0});
  int iterations = 0;
  parallel_team(n >= 2048, [&](Team& team) {
    const std::size_t b0 = team.begin(blocks), b1 = team.end(blocks);
    double* Q = b.q.data();
    double* R = b.r.data();
    double* Z = b.z.data();
    double* DV = b.dv.data();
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
      for (std::size_t blk = b0; blk < b1; ++blk) {
        double acc = 0.0;
        for (std::size_t p = blk * kBlock, pe = std::min(n, p + kBlock); p < pe; ++p) {
          double* d = next + 3 * p;
          direction(p, d);
          double* q = Q + 3 * p;
          apply_row(m, b, m.mass_kg[static_cast<Eigen::Index>(p)] + drag, p, d, direction, q);
          filter_one(m, b, p, q);
          acc += d[0] * q[0] + d[1] * q[1] + d[2] * q[2];
        }
        b.partial_pq[blk] = acc;
      }
      team.barrier();
      double pq = 0.0;
      for (const double part : b.partial_pq) pq += part;
      if (!(pq > 0.0)) break;
      const double alpha = rz / pq;
      for (std::size_t blk = b0; blk < b1; ++blk) {
        double acc_rz = 0.0, acc_rr = 0.0;
        for (std::size_t p = blk * kBlock, pe = std::min(n, p + kBlock); p < pe; ++p) {
          double* r = R + 3 * p;
          const double* q = Q + 3 * p;
          const double* d = next + 3 * p;
          for (int c = 0; c < 3; ++c) {
            DV[3 * p + c] += alpha * d[c];
            r[c] -= alpha * q[c];
          }
          double* z = Z + 3 * p;
          apply_block(b.precond[p], r, z);
          filter_one(m, b, p, z);
          for (int c = 0; c < 3; ++c) {
            acc_rz += r[c] * z[c];
            acc_rr += r[c] * r[c];
          }
        }
        b.partial[blk] = {acc_rz, acc_rr};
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
    if (team.part() == 0) iterations = it;
  });
  prof.cg_iterations += iterations;
}

// reaction = A dv - b in the held knots' rows (the rest is not read).
void held_reactions(const Model& m, const IntegratorBuffers& b, double drag, Eigen::Matrix3Xd& reaction) {
  reaction.resize(3, b.dv.cols());
  const double* X = b.dv.data();
  for (std::size_t p = 0; p < b.contact_ball.size(); ++p) {
    if (b.contact_ball[p] < 0) continue;
    double* y = reaction.data() + 3 * p;
    apply_row(m, b, m.mass_kg[static_cast<Eigen::Index>(p)] + drag, p, X + 3 * p,
              [X](std::size_t o, double* xo) {
                xo[0] = X[3 * o];
                xo[1] = X[3 * o + 1];
                xo[2] = X[3 * o + 2];
              },
              y);
    for (int c = 0; c < 3; ++c) y[c] -= b.rhs(c, static_cast<Eigen::Index>(p));
  }
}

}  // namespace

void implicit_euler(const Model& m, State& s, double h, IntegratorBuffers& b, Profile& prof) {
  ++prof.derivative_evaluations;
  accumulate_forces(m, s, b.forces, prof);
  const Eigen::Index np = s.x.cols();
  // Air drag and wind are -c v in the velocity: one diagonal term of the solve.
  const double drag = h * ((m.has(Effect::kAirDrag) ? m.air_drag_n_s_m : 0.0) +
                           (m.has(Effect::kWind) ? m.wind_drag_n_s_m : 0.0));

  // Right-hand side h f0 + h^2 K v0.
  b.rhs = h * b.forces.f;
  spring_blocks(m, s, h, b);
  spread_blocks(m, b);
  build_preconditioner(m, b, drag);
  int held = hold_contact_knots(m, s, h, b);

  // Contact is one-sided: a hold that ends up pulling its knot towards the
  // ball (the knot was leaving) is let go, and the system solved again.
  Eigen::Matrix3Xd& reaction = b.q;
  for (int pass = 0; pass < 2; ++pass) {
    solve_filtered(m, b, drag, held, prof);
    if (held == 0) break;
    // What the holds did to each held knot, A dv - b along its normal.
    held_reactions(m, b, drag, reaction);
    int released = 0;
    for (Eigen::Index p = 0; p < np; ++p) {
      auto& ball = b.contact_ball[static_cast<std::size_t>(p)];
      if (ball >= 0 && reaction.col(p).dot(b.contact_n.col(p)) > 0.0) {
        ball = -1;
        b.dv_target.col(p).setZero();
        ++released;
      }
    }
    if (released == 0) break;
    held -= released;
  }
  s.v += b.dv;
  s.x += h * s.v;

  // Balls: backward Euler with their (linear) drag, the knots' reactions, then positions.
  for (Eigen::Index i = 0; i < s.bx.cols(); ++i) {
    const Throw& t = m.throws[static_cast<std::size_t>(i)];
    // bf holds -c v0; backward drag is -c v1: m v1 = m v0 + h (bf + c v0) - h c v1.
    Eigen::Vector3d momentum = (t.mass_kg + drag) * s.bv.col(i) + h * b.forces.bf.col(i);
    if (held > 0)
      for (Eigen::Index p = 0; p < np; ++p) {
        if (b.contact_ball[static_cast<std::size_t>(p)] != i) continue;
        // The hold pushed the knot away from the ball (along -n); the ball gets the opposite.
        momentum -= reaction.col(p).dot(b.contact_n.col(p)) * b.contact_n.col(p);
      }
    s.bv.col(i) = momentum / (t.mass_kg + drag);
    s.bw.col(i) += h * b.forces.btau.col(i) / ball_inertia(t.mass_kg, t.radius_m);
    s.bx.col(i) += h * s.bv.col(i);
  }
  rotate_orientations(s, h);
}

}  // namespace swish
