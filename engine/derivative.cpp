#include "derivative.hpp"

#include <cmath>

#include "parallel.hpp"

namespace swish {

namespace {

// Hooke spring and damper along each spring of one kind, fused in one pass
// that writes each spring's force on its i end to out (3 x n_springs):
//   spring: F_i = -ks (|d| - L0) d/|d|,   damper: F_i = -kd ((v_i - v_j) . u) u,
// with d = x_i - x_j, u = d/|d|, and F_j = -F_i. A zero-length spring has no
// direction and exerts nothing. Writing per spring, not per particle, leaves
// no chain of updates to one particle's force between consecutive springs.
template <bool kSpring, bool kDamper>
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
    if constexpr (kSpring) mag -= ks * (l - L[k]);
    if constexpr (kDamper) {
      const double dvx = v[a] - v[b], dvy = v[a + 1] - v[b + 1], dvz = v[a + 2] - v[b + 2];
      mag -= kd * (dvx * dx + dvy * dy + dvz * dz) * inv_l;
    }
    mag *= inv_l;
    out[3 * k] = mag * dx;
    out[3 * k + 1] = mag * dy;
    out[3 * k + 2] = mag * dz;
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

// Ground contact at force level, as the reference states it: a body within
// tolerance of the plane and not moving away has the pushing part of its force
// cancelled, f_c = -(N.f) N when N.f < 0, and feels friction of magnitude
// k_f (-N.f) against its sliding velocity, taken from the force before the
// contact cancels it. (The reference multiplies by v_t itself, which is not a
// force; we use Coulomb's direction v_t/|v_t|, regularised below 1 cm/s.)
// Returns the friction force; f is updated in place.
inline Eigen::Vector3d ground_contact(double friction, const Eigen::Vector3d& v_slide,
                                      Eigen::Ref<Eigen::Vector3d> f) {
  const double fn = f.y();
  if (fn >= 0.0) return Eigen::Vector3d::Zero();
  f.y() = 0.0;
  Eigen::Vector3d vt(v_slide.x(), 0.0, v_slide.z());
  const double speed = vt.norm();
  const Eigen::Vector3d ff = (-friction * -fn / std::max(speed, kFrictionRegularization_m_s)) * vt;
  f += ff;
  return ff;
}

void particle_forces(const Model& m, const State& s, ForceBuffers& buf, Profile& profile) {
  const Eigen::Index n = s.x.cols();
  buf.f.setZero(3, n);
  if (m.has(Effect::kGravity)) {
    buf.f.noalias() = m.gravity_m_s2 * m.mass_kg.transpose();
    profile.count(Effect::kGravity, n);
  }
  const bool springs = m.has(Effect::kSprings), dampers = m.has(Effect::kDampers);
  if (springs || dampers) {
    buf.spring_f.resize(3, static_cast<Eigen::Index>(m.n_springs()));
    double* out = buf.spring_f.data();
    for (const SpringSet& set : m.springs) {
      parallel_for(set.size(), [&](std::size_t b, std::size_t e) {
        if (springs && dampers) spring_forces<true, true>(set, s.x.data(), s.v.data(), out, b, e);
        else if (springs) spring_forces<true, false>(set, s.x.data(), s.v.data(), out, b, e);
        else spring_forces<false, true>(set, s.x.data(), s.v.data(), out, b, e);
      });
      out += 3 * set.size();
      const auto k = static_cast<std::int64_t>(set.size());
      if (springs) profile.count(Effect::kSprings, k);
      if (dampers) profile.count(Effect::kDampers, k);
    }
    gather_spring_values(m, buf.spring_f, buf.f);
  }
  if (m.has(Effect::kAirDrag)) {
    buf.f -= m.air_drag_n_s_m * s.v;
    profile.count(Effect::kAirDrag, n);
  }
  if (m.has(Effect::kWind)) {
    // Drag relative to the moving air: c (w - v).
    buf.f.colwise() += m.wind_drag_n_s_m * m.wind_m_s;
    buf.f -= m.wind_drag_n_s_m * s.v;
    profile.count(Effect::kWind, n);
  }
  if (m.has(Effect::kNetGround)) {
    const double reach = m.ground_y_m + m.epsilon_m;
    for (Eigen::Index p = 0; p < n; ++p)
      if (s.x(1, p) < reach && s.v(1, p) <= 0.0) ground_contact(m.friction, s.v.col(p), buf.f.col(p));
    profile.count(Effect::kNetGround, n);
  }
}

void ball_forces(const Model& m, const State& s, ForceBuffers& buf, Profile& profile) {
  const Eigen::Index nb = s.bx.cols();
  buf.bf.setZero(3, nb);
  buf.btau.setZero(3, nb);
  if (nb == 0) return;
  for (Eigen::Index b = 0; b < nb; ++b) {
    const Throw& t = m.throws[static_cast<std::size_t>(b)];
    if (m.has(Effect::kGravity)) buf.bf.col(b) += t.mass_kg * m.gravity_m_s2;
    if (m.has(Effect::kAirDrag)) buf.bf.col(b) -= m.air_drag_n_s_m * s.bv.col(b);
    if (m.has(Effect::kWind)) buf.bf.col(b) += m.wind_drag_n_s_m * (m.wind_m_s - s.bv.col(b));
  }
  if (m.has(Effect::kBallGround)) {
    // The ground bears what pushes a ball into it (the reference's force
    // cancellation); friction and rolling resistance are impulses of the
    // collision stage, bounded by what the ground bore over the step.
    for (Eigen::Index b = 0; b < nb; ++b) {
      const double r = m.throws[static_cast<std::size_t>(b)].radius_m;
      if (s.bx(1, b) - r >= m.ground_y_m + m.epsilon_m || s.bv(1, b) > 0.0) continue;
      buf.bf(1, b) = std::max(0.0, buf.bf(1, b));
    }
    profile.count(Effect::kBallGround, nb);
  }
}

}  // namespace

void gather_spring_values(const Model& m, const Eigen::Matrix3Xd& per_spring, Eigen::Matrix3Xd& per_particle) {
  // Only the particles' columns: implicit Euler's vectors carry the balls after them.
  parallel_for(m.n_particles(),
               [&](std::size_t b, std::size_t e) { gather_range(m, per_spring, per_particle, b, e); }, 1024);
}

void accumulate_forces(const Model& model, const State& s, ForceBuffers& buf, Profile& profile) {
  particle_forces(model, s, buf, profile);
  ball_forces(model, s, buf, profile);
}

void evaluate(const Model& m, const State& s, Rate& out, ForceBuffers& buf, Profile& profile) {
  ++profile.derivative_evaluations;
  accumulate_forces(m, s, buf, profile);
  out.resize_like(s);
  out.x = s.v;
  out.v.noalias() = buf.f * m.inv_mass.asDiagonal();
  const Eigen::Index nb = s.bx.cols();
  out.bx = s.bv;
  for (Eigen::Index b = 0; b < nb; ++b) {
    const Throw& t = m.throws[static_cast<std::size_t>(b)];
    out.bv.col(b) = buf.bf.col(b) / t.mass_kg;
    out.bw.col(b) = buf.btau.col(b) / ball_inertia(t.mass_kg, t.radius_m);
    out.bq.col(b) = quaternion_rate(s.bq.col(b), s.bw.col(b));
  }
}

}  // namespace swish
