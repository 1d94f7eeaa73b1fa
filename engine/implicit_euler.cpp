// Backward Euler for the coupled system: see integrators.hpp.

#include <Eigen/LU>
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
  b.u.resize(3, total);
  b.alpha.resize(total);
  b.beta.resize(total);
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
        if (!(l > 0.0) || (ks == 0.0 && kd == 0.0)) {
          b.u.col(n).setZero();
          b.alpha[n] = b.beta[n] = 0.0;
          b.spring_y.col(n).setZero();
          continue;
        }
        const Eigen::Vector3d u = d / l;
        const double c = std::max(0.0, 1.0 - set.rest_m[k] / l);
        b.u.col(n) = u;
        b.beta[n] = h * h * ks * c;
        b.alpha[n] = h * kd + h * h * ks - b.beta[n];
        // h^2 K_s dv with K_s dv = -ks (c dv + (1 - c) u (u.dv)).
        const Eigen::Vector3d dv = s.v.col(i) - s.v.col(j);
        b.spring_y.col(n) = (-h * h * ks) * (c * dv + (1.0 - c) * u.dot(dv) * u);
      }
    });
    offset += static_cast<Eigen::Index>(set.size());
  }
  gather_spring_values(m, b.spring_y, b.rhs);
}

// y = A x for A = M + h c_drag I + sum_s A_s over (i,i), (j,j), -(i,j), -(j,i).
// Two passes, as the forces: each spring's A_s (x_i - x_j) into b.spring_y,
// then gathered per particle over the adjacency. Pinned rows are left to the
// filter.
// b.spring_y = A_s (x_i - x_j) for every spring (the matvec's first pass).
void spring_pass(const Model& m, IntegratorBuffers& b, const Eigen::Matrix3Xd& x) {
  const std::size_t ns = m.n_springs();
  b.spring_y.resize(3, static_cast<Eigen::Index>(ns));
  const double* X = x.data();
  const double* U = b.u.data();
  const double* alpha = b.alpha.data();
  const double* beta = b.beta.data();
  const std::int32_t* I = m.spring_i.data();
  const std::int32_t* J = m.spring_j.data();
  double* Y = b.spring_y.data();
  parallel_for(ns, [&](std::size_t begin, std::size_t end) {
    for (std::size_t k = begin; k < end; ++k) {
      const std::size_t i = 3 * static_cast<std::size_t>(I[k]), j = 3 * static_cast<std::size_t>(J[k]);
      const double dx = X[i] - X[j], dy = X[i + 1] - X[j + 1], dz = X[i + 2] - X[j + 2];
      const double* u = U + 3 * k;
      const double au = alpha[k] * (u[0] * dx + u[1] * dy + u[2] * dz), bt = beta[k];
      Y[3 * k] = au * u[0] + bt * dx;
      Y[3 * k + 1] = au * u[1] + bt * dy;
      Y[3 * k + 2] = au * u[2] + bt * dz;
    }
  });
}

void apply_system(const Model& m, IntegratorBuffers& b, double diag_drag, const Eigen::Matrix3Xd& x,
                  Eigen::Matrix3Xd& y) {
  spring_pass(m, b, x);
  const double* X = x.data();
  const double* Y = b.spring_y.data();
  y.resize(3, x.cols());
  const std::int32_t* start = m.adjacency_start.data();
  const std::int32_t* adj = m.adjacency.data();
  double* out = y.data();
  parallel_for(static_cast<std::size_t>(x.cols()), [&](std::size_t begin, std::size_t end) {
    for (std::size_t p = begin; p < end; ++p) {
      const double d = m.mass_kg[static_cast<Eigen::Index>(p)] + diag_drag;
      double yx = d * X[3 * p], yy = d * X[3 * p + 1], yz = d * X[3 * p + 2];
      for (std::int32_t e = start[p]; e < start[p + 1]; ++e) {
        const double* a = Y + 3 * static_cast<std::size_t>(adj[e] >> 1);
        if (adj[e] & 1) {
          yx -= a[0];
          yy -= a[1];
          yz -= a[2];
        } else {
          yx += a[0];
          yy += a[1];
          yz += a[2];
        }
      }
      out[3 * p] = yx;
      out[3 * p + 1] = yy;
      out[3 * p + 2] = yz;
    }
  }, 1024);
}

// Block-Jacobi: per particle the inverse of its 3 x 3 diagonal block of A,
// gathered over its springs.
void build_preconditioner(const Model& m, IntegratorBuffers& b, double diag_drag) {
  const auto np = static_cast<std::size_t>(m.n_particles());
  b.precond.resize(np);
  parallel_for(np, [&](std::size_t begin, std::size_t end) {
    for (std::size_t p = begin; p < end; ++p) {
      const auto pi = static_cast<Eigen::Index>(p);
      if (m.inv_mass[pi] == 0.0) {
        b.precond[p].setZero();
        continue;
      }
      Eigen::Matrix3d block = Eigen::Matrix3d::Identity() * (m.mass_kg[pi] + diag_drag);
      for (std::int32_t e = m.adjacency_start[p]; e < m.adjacency_start[p + 1]; ++e) {
        const Eigen::Index k = m.adjacency[static_cast<std::size_t>(e)] >> 1;
        block += b.alpha[k] * b.u.col(k) * b.u.col(k).transpose();
        block.diagonal().array() += b.beta[k];
      }
      b.precond[p] = block.inverse();
    }
  }, 1024);
}

void precondition(const IntegratorBuffers& b, const Eigen::Matrix3Xd& r, Eigen::Matrix3Xd& z) {
  parallel_for(static_cast<std::size_t>(r.cols()), [&](std::size_t begin, std::size_t end) {
    for (std::size_t p = begin; p < end; ++p) {
      const auto pi = static_cast<Eigen::Index>(p);
      z.col(pi) = b.precond[p] * r.col(pi);
    }
  }, 2048);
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

template <typename F>
std::array<double, 2> blocked_sums(IntegratorBuffers& b, std::size_t n, F per_range) {
  const std::size_t blocks = (n + kBlock - 1) / kBlock;
  b.partial.resize(blocks);
  parallel_for(blocks, [&](std::size_t b0, std::size_t b1) {
    for (std::size_t k = b0; k < b1; ++k) b.partial[k] = per_range(k * kBlock, std::min(n, (k + 1) * kBlock));
  }, 2);
  std::array<double, 2> sum{0.0, 0.0};
  for (const auto& part : b.partial) {
    sum[0] += part[0];
    sum[1] += part[1];
  }
  return sum;
}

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

// Baraff & Witkin's modified PCG: dv = dv_target on the held components, the
// system solved on the rest, warm-started from the last solution. Each
// iteration is four parallel passes: the springs' A_s p, then per particle
// q = A p with p.q, the updates of dv, r and z with r.z and r.r, and the new
// direction.
void solve_filtered(const Model& m, IntegratorBuffers& b, double drag, Profile& prof) {
  const Eigen::Index np = b.rhs.cols();
  const auto n = static_cast<std::size_t>(np);
  b.r.resize(3, np);
  b.q.resize(3, np);
  b.z.resize(3, np);
  if (b.dv.cols() != np) b.dv.setZero(3, np);
  filter(m, b, b.dv);
  b.dv += b.dv_target;
  b.z = b.rhs;
  filter(m, b, b.z);
  const double norm_b = b.z.squaredNorm();
  apply_system(m, b, drag, b.dv, b.q);
  b.r = b.rhs - b.q;
  filter(m, b, b.r);
  precondition(b, b.r, b.z);
  filter(m, b, b.z);
  b.p = b.z;
  double rz = (b.r.array() * b.z.array()).sum();
  double rr = b.r.squaredNorm();
  const double target = m.cg_tolerance * m.cg_tolerance * std::max(norm_b, 1e-300);
  const std::int32_t* start = m.adjacency_start.data();
  const std::int32_t* adj = m.adjacency.data();
  for (int it = 0; it < m.cg_max_iterations && rr > target; ++it) {
    spring_pass(m, b, b.p);
    const double* Y = b.spring_y.data();
    const double pq = blocked_sums(b, n, [&](std::size_t p0, std::size_t p1) {
      double acc = 0.0;
      for (std::size_t p = p0; p < p1; ++p) {
        const double d = m.mass_kg[static_cast<Eigen::Index>(p)] + drag;
        const double* x = b.p.data() + 3 * p;
        double y[3] = {d * x[0], d * x[1], d * x[2]};
        for (std::int32_t e = start[p]; e < start[p + 1]; ++e) {
          const double* a = Y + 3 * static_cast<std::size_t>(adj[e] >> 1);
          const double sign = (adj[e] & 1) ? -1.0 : 1.0;
          y[0] += sign * a[0];
          y[1] += sign * a[1];
          y[2] += sign * a[2];
        }
        filter_one(m, b, p, y);
        double* q = b.q.data() + 3 * p;
        q[0] = y[0];
        q[1] = y[1];
        q[2] = y[2];
        acc += x[0] * y[0] + x[1] * y[1] + x[2] * y[2];
      }
      return std::array<double, 2>{acc, 0.0};
    })[0];
    if (!(pq > 0.0)) break;
    const double alpha = rz / pq;
    const auto sums = blocked_sums(b, n, [&](std::size_t p0, std::size_t p1) {
      std::array<double, 2> acc{0.0, 0.0};
      for (std::size_t p = p0; p < p1; ++p) {
        const auto pi = static_cast<Eigen::Index>(p);
        b.dv.col(pi) += alpha * b.p.col(pi);
        b.r.col(pi) -= alpha * b.q.col(pi);
        b.z.col(pi) = b.precond[p] * b.r.col(pi);
        acc[0] += b.r.col(pi).dot(b.z.col(pi));
        acc[1] += b.r.col(pi).squaredNorm();
      }
      return acc;
    });
    const double beta = sums[0] / rz;
    rz = sums[0];
    rr = sums[1];
    parallel_for(n, [&](std::size_t p0, std::size_t p1) {
      for (std::size_t p = p0; p < p1; ++p) {
        const auto pi = static_cast<Eigen::Index>(p);
        b.p.col(pi) = b.z.col(pi) + beta * b.p.col(pi);
        filter_one(m, b, p, b.p.data() + 3 * p);
      }
    }, 2048);
    ++prof.cg_iterations;
  }
}

}  // namespace

void implicit_euler(const Model& m, State& s, double h, IntegratorBuffers& b, Profile& prof) {
  ++prof.derivative_evaluations;
  accumulate_forces(m, s, b.forces, prof);
  const Eigen::Index np = s.x.cols();
  const double drag = m.has(Effect::kAirDrag) ? h * m.air_drag_n_s_m : 0.0;

  // Right-hand side h f0 + h^2 K v0.
  b.rhs = h * b.forces.f;
  spring_blocks(m, s, h, b);
  build_preconditioner(m, b, drag);
  int held = hold_contact_knots(m, s, h, b);

  // Contact is one-sided: a hold that ends up pulling its knot towards the
  // ball (the knot was leaving) is let go, and the system solved again.
  Eigen::Matrix3Xd& reaction = b.q;
  for (int pass = 0; pass < 2; ++pass) {
    solve_filtered(m, b, drag, prof);
    if (held == 0) break;
    // What the holds did to each held knot, A dv - b along its normal.
    apply_system(m, b, drag, b.dv, reaction);
    reaction -= b.rhs;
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
