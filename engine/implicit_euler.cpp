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
// restricted to the free particles.
void apply_system(const Model& m, const IntegratorBuffers& b, double diag_drag, const Eigen::Matrix3Xd& x,
                  Eigen::Matrix3Xd& y) {
  y.noalias() = x * (m.mass_kg.array() + diag_drag).matrix().asDiagonal();
  Eigen::Index n = 0;
  for (const SpringSet& set : m.springs)
    for (std::size_t k = 0; k < set.size(); ++k, ++n) {
      const Eigen::Index i = set.i[k], j = set.j[k];
      const Eigen::Vector3d d = x.col(i) - x.col(j);
      const Eigen::Vector3d ad = b.alpha[n] * b.u.col(n).dot(d) * b.u.col(n) + b.beta[n] * d;
      y.col(i) += ad;
      y.col(j) -= ad;
    }
  for (Eigen::Index p = 0; p < y.cols(); ++p)
    if (m.inv_mass[p] == 0.0) y.col(p).setZero();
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

}  // namespace

void implicit_euler(const Model& m, State& s, double h, IntegratorBuffers& b, Profile& prof) {
  ++prof.derivative_evaluations;
  accumulate_forces(m, s, b.forces, prof);
  const Eigen::Index np = s.x.cols();
  const double drag = m.has(Effect::kAirDrag) ? h * m.air_drag_n_s_m : 0.0;

  // Right-hand side h f0 + h^2 K v0, pinned rows zero.
  b.rhs = h * b.forces.f;
  spring_blocks(m, s, h, b);
  for (Eigen::Index p = 0; p < np; ++p)
    if (m.inv_mass[p] == 0.0) b.rhs.col(p).setZero();
  build_preconditioner(m, b, drag);

  // Preconditioned CG from the explicit guess dv = h M^-1 f0.
  b.dv.noalias() = h * b.forces.f * m.inv_mass.asDiagonal();
  b.r.resize(3, np);
  b.q.resize(3, np);
  b.z.resize(3, np);
  apply_system(m, b, drag, b.dv, b.q);
  b.r = b.rhs - b.q;
  precondition(b, b.r, b.z);
  b.p = b.z;
  double rz = (b.r.array() * b.z.array()).sum();
  const double target = m.cg_tolerance * m.cg_tolerance * std::max(b.rhs.squaredNorm(), 1e-300);
  for (int it = 0; it < m.cg_max_iterations && b.r.squaredNorm() > target; ++it) {
    apply_system(m, b, drag, b.p, b.q);
    const double pq = (b.p.array() * b.q.array()).sum();
    if (!(pq > 0.0)) break;
    const double a = rz / pq;
    b.dv += a * b.p;
    b.r -= a * b.q;
    precondition(b, b.r, b.z);
    const double rz_new = (b.r.array() * b.z.array()).sum();
    b.p = b.z + (rz_new / rz) * b.p;
    rz = rz_new;
    ++prof.cg_iterations;
  }
  s.v += b.dv;
  s.x += h * s.v;

  // Balls: backward Euler with their (linear) drag, then positions.
  for (Eigen::Index i = 0; i < s.bx.cols(); ++i) {
    const Throw& t = m.throws[static_cast<std::size_t>(i)];
    // bf holds -c v0; backward drag is -c v1: m v1 = m v0 + h (bf + c v0) - h c v1.
    s.bv.col(i) = ((t.mass_kg + drag) * s.bv.col(i) + h * b.forces.bf.col(i)) / (t.mass_kg + drag);
    s.bw.col(i) += h * b.forces.btau.col(i) / ball_inertia(t.mass_kg, t.radius_m);
    s.bx.col(i) += h * s.bv.col(i);
  }
  rotate_orientations(s, h);
}

}  // namespace swish
