// Backward Euler for the coupled system: see integrators.hpp.

#include <Eigen/LU>
#include <cmath>

#include "integrators.hpp"

namespace swish {

namespace {

// Per spring, with d = x_i - x_j, l = |d|, u = d / l and c = max(0, 1 - L0/l):
//   df_i/dx_i = -ks (c (I - u u^T) + u u^T)   (c clamped at 0 keeps it definite
//   for compressed springs, as Choi & Ko 2002 suggest), df_i/dv_i = -kd u u^T,
// so -h D_s - h^2 K_s = alpha u u^T + beta I with beta = h^2 ks c and
// alpha = h kd + h^2 ks - beta. Also adds h K v0 to rhs.
void spring_blocks(const Model& m, const State& s, double h, IntegratorBuffers& b) {
  const bool springs = m.has(Effect::kSprings), dampers = m.has(Effect::kDampers);
  const auto total = static_cast<Eigen::Index>(m.n_springs());
  b.u.resize(3, total);
  b.alpha.resize(total);
  b.beta.resize(total);
  Eigen::Index n = 0;
  for (const SpringSet& set : m.springs) {
    const double ks = springs ? set.stiffness_n_m : 0.0, kd = dampers ? set.damper_n_s_m : 0.0;
    for (std::size_t k = 0; k < set.size(); ++k, ++n) {
      const Eigen::Index i = set.i[k], j = set.j[k];
      const Eigen::Vector3d d = s.x.col(i) - s.x.col(j);
      const double l = d.norm();
      if (!(l > 0.0) || (ks == 0.0 && kd == 0.0)) {
        b.u.col(n).setZero();
        b.alpha[n] = b.beta[n] = 0.0;
        continue;
      }
      const Eigen::Vector3d u = d / l;
      const double c = std::max(0.0, 1.0 - set.rest_m[k] / l);
      b.u.col(n) = u;
      b.beta[n] = h * h * ks * c;
      b.alpha[n] = h * kd + h * h * ks - b.beta[n];
      // h K v0, K_s dv = -ks (c dv + (1 - c) u (u.dv)).
      const Eigen::Vector3d dv = s.v.col(i) - s.v.col(j);
      const Eigen::Vector3d kv = -ks * (c * dv + (1.0 - c) * u.dot(dv) * u);
      b.rhs.col(i) += h * h * kv;
      b.rhs.col(j) -= h * h * kv;
    }
  }
}

// y = A x for A = M + h c_drag I + sum_s A_s over (i,i), (j,j), -(i,j), -(j,i),
// restricted to the free particles. Two passes, as the forces: each spring's
// A_s (x_i - x_j) into b.spring_y, then gathered per particle over the
// adjacency (no chain of updates to one particle between springs).
void apply_system(const Model& m, IntegratorBuffers& b, double diag_drag, const Eigen::Matrix3Xd& x,
                  Eigen::Matrix3Xd& y) {
  const auto ns = static_cast<Eigen::Index>(m.n_springs());
  b.spring_y.resize(3, ns);
  const double* X = x.data();
  const double* U = b.u.data();
  const double* alpha = b.alpha.data();
  const double* beta = b.beta.data();
  double* Y = b.spring_y.data();
  Eigen::Index k = 0;
  for (const SpringSet& set : m.springs) {
    const std::int32_t* I = set.i.data();
    const std::int32_t* J = set.j.data();
    for (std::size_t n = 0; n < set.size(); ++n, ++k) {
      const std::size_t i = 3 * static_cast<std::size_t>(I[n]), j = 3 * static_cast<std::size_t>(J[n]);
      const double dx = X[i] - X[j], dy = X[i + 1] - X[j + 1], dz = X[i + 2] - X[j + 2];
      const double* u = U + 3 * k;
      const double au = alpha[k] * (u[0] * dx + u[1] * dy + u[2] * dz), bt = beta[k];
      Y[3 * k] = au * u[0] + bt * dx;
      Y[3 * k + 1] = au * u[1] + bt * dy;
      Y[3 * k + 2] = au * u[2] + bt * dz;
    }
  }
  y.resize(3, x.cols());
  const std::int32_t* start = m.adjacency_start.data();
  const std::int32_t* adj = m.adjacency.data();
  double* out = y.data();
  for (Eigen::Index p = 0; p < x.cols(); ++p) {
    if (m.inv_mass[p] == 0.0) {
      out[3 * p] = out[3 * p + 1] = out[3 * p + 2] = 0.0;
      continue;
    }
    const double d = m.mass_kg[p] + diag_drag;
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
}

void build_preconditioner(const Model& m, IntegratorBuffers& b, double diag_drag) {
  const Eigen::Index np = static_cast<Eigen::Index>(m.n_particles());
  std::vector<Eigen::Matrix3d>& P = b.precond;
  P.assign(static_cast<std::size_t>(np), Eigen::Matrix3d::Zero());
  for (Eigen::Index p = 0; p < np; ++p)
    P[static_cast<std::size_t>(p)].diagonal().setConstant(m.mass_kg[p] + diag_drag);
  Eigen::Index n = 0;
  for (const SpringSet& set : m.springs)
    for (std::size_t k = 0; k < set.size(); ++k, ++n) {
      const Eigen::Matrix3d A =
          b.alpha[n] * b.u.col(n) * b.u.col(n).transpose() + b.beta[n] * Eigen::Matrix3d::Identity();
      P[static_cast<std::size_t>(set.i[k])] += A;
      P[static_cast<std::size_t>(set.j[k])] += A;
    }
  for (Eigen::Index p = 0; p < np; ++p) {
    auto& block = P[static_cast<std::size_t>(p)];
    block = m.inv_mass[p] == 0.0 ? Eigen::Matrix3d::Zero() : Eigen::Matrix3d(block.inverse());
  }
}

void precondition(const IntegratorBuffers& b, const Eigen::Matrix3Xd& r, Eigen::Matrix3Xd& z) {
  for (Eigen::Index p = 0; p < r.cols(); ++p) z.col(p) = b.precond[static_cast<std::size_t>(p)] * r.col(p);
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

// Baraff & Witkin's modified PCG: dv = dv_target on the held components, the
// system solved on the rest, warm-started from the last solution.
void solve_filtered(const Model& m, IntegratorBuffers& b, double drag, Profile& prof) {
  const Eigen::Index np = b.rhs.cols();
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
  const double target = m.cg_tolerance * m.cg_tolerance * std::max(norm_b, 1e-300);
  for (int it = 0; it < m.cg_max_iterations && b.r.squaredNorm() > target; ++it) {
    apply_system(m, b, drag, b.p, b.q);
    filter(m, b, b.q);
    const double pq = (b.p.array() * b.q.array()).sum();
    if (!(pq > 0.0)) break;
    const double a = rz / pq;
    b.dv += a * b.p;
    b.r -= a * b.q;
    precondition(b, b.r, b.z);
    const double rz_new = (b.r.array() * b.z.array()).sum();
    b.p = b.z + (rz_new / rz) * b.p;
    filter(m, b, b.p);
    rz = rz_new;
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
