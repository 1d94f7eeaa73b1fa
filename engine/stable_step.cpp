#include "engine/stable_step.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <vector>

#include "engine/effects/effect.hpp"
#include "engine/integrators/integrators.hpp"
#include "engine/limits.hpp"

namespace swish {

namespace {

// Calls visit(i, j, c, u, t) for every spring whose kind has coef c != 0:
// its ends, its unit direction u and its tangent factor t. At rest
// (at == nullptr) u is the rest direction and t = 0. At a state, with
// `tangent`, t = max(0, 1 - L0/l), so that a stiffness block is
// u u^T + t (I - u u^T) and a taut net's sideways stiffness counts; damper
// blocks stay u u^T (tangent false).
template <typename Coef, typename Visit>
void for_each_spring_block(const Model& m, Coef coef, const Eigen::Matrix3Xd* at, bool tangent, Visit visit) {
  const Eigen::Matrix3Xd& pos = at != nullptr ? *at : m.rest_position_m;
  for (int k = 0; k < kSpringKinds; ++k) {
    const SpringSet& set = m.springs[k];
    const double c = coef(k);
    if (c == 0.0) continue;
    for (std::size_t n = 0; n < set.size(); ++n) {
      const Eigen::Index i = set.i[n], j = set.j[n];
      Eigen::Vector3d u = pos.col(i) - pos.col(j);
      const double l = u.norm();
      if (l == 0.0) continue;
      u /= l;
      const double t = tangent ? std::max(0.0, 1.0 - set.rest_m[n] / l) : 0.0;
      visit(i, j, c, u, t);
    }
  }
}

// y = M^-1/2 S M^-1/2 x for S = sum over springs of coef(kind) times the
// spring's block in the Laplacian pattern; pinned particles left out.
template <typename Coef>
void apply_scaled(const Model& m, Coef coef, const Eigen::Matrix3Xd* at, bool tangent, const Eigen::Matrix3Xd& x,
                  Eigen::Matrix3Xd& y) {
  y.setZero(3, x.cols());
  for_each_spring_block(m, coef, at, tangent,
                        [&](Eigen::Index i, Eigen::Index j, double c, const Eigen::Vector3d& u, double t) {
                          const double si = std::sqrt(m.inv_mass[i]), sj = std::sqrt(m.inv_mass[j]);
                          const Eigen::Vector3d d = si * x.col(i) - sj * x.col(j);
                          const Eigen::Vector3d f = c * ((1.0 - t) * u.dot(d) * u + t * d);
                          y.col(i) += si * f;
                          y.col(j) -= sj * f;
                        });
}

// The largest eigenvalue of one knot's own 3 x 3 diagonal block of
// M^-1/2 S M^-1/2 (the same blocks apply_scaled sums), over all free knots,
// and its vector (unit, at that knot). A Rayleigh quotient, so a lower bound
// on the top eigenvalue that no start vector can miss: a net whose only
// mode is one knot on one spring is found here exactly.
template <typename Coef>
double top_local_block(const Model& m, Coef coef, const Eigen::Matrix3Xd* at, bool tangent, Eigen::Matrix3Xd& x) {
  const Eigen::Index n = static_cast<Eigen::Index>(m.n_particles());
  std::vector<Eigen::Matrix3d> block(static_cast<std::size_t>(n), Eigen::Matrix3d::Zero());
  for_each_spring_block(
      m, coef, at, tangent, [&](Eigen::Index i, Eigen::Index j, double c, const Eigen::Vector3d& u, double t) {
        const Eigen::Matrix3d b = c * ((1.0 - t) * u * u.transpose() + t * Eigen::Matrix3d::Identity());
        block[static_cast<std::size_t>(i)] += m.inv_mass[i] * b;
        block[static_cast<std::size_t>(j)] += m.inv_mass[j] * b;
      });
  double best = 0.0;
  Eigen::Index at_knot = -1;
  Eigen::Vector3d dir = Eigen::Vector3d::Zero();
  for (Eigen::Index p = 0; p < n; ++p) {
    if (m.inv_mass[p] == 0.0) continue;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(block[static_cast<std::size_t>(p)]);
    if (eig.eigenvalues()(2) > best) {
      best = eig.eigenvalues()(2);
      at_knot = p;
      dir = eig.eigenvectors().col(2);
    }
  }
  x.setZero(3, n);
  if (at_knot >= 0) x.col(at_knot) = dir;
  return best;
}

// Largest eigenvalue of M^-1/2 S M^-1/2 and its vector: power iteration from
// the stiffest knot's own mode plus seeded noise of unequal magnitudes on
// every free knot (so that no mode is left out by symmetry, as a start of
// +-1 entries left out a spring at 45 degrees), never below the top local
// block's eigenvalue.
template <typename Coef>
double top_eigen(const Model& m, Coef coef, const Eigen::Matrix3Xd* at, bool tangent, Eigen::Matrix3Xd& x) {
  const Eigen::Index n = static_cast<Eigen::Index>(m.n_particles());
  Eigen::Matrix3Xd local;
  const double local_top = top_local_block(m, coef, at, tangent, local);
  x = local;
  std::uint32_t h = 12345u;
  for (Eigen::Index p = 0; p < n; ++p)
    for (int a = 0; a < 3; ++a) {
      h = h * 1664525u + 1013904223u;
      const double u = static_cast<double>(h >> 8) / static_cast<double>(1u << 24);  // [0, 1)
      if (m.inv_mass[p] != 0.0) x(a, p) += (h & 1 ? 1.0 : -1.0) * (0.25 + u) / std::sqrt(static_cast<double>(n));
    }
  if (x.squaredNorm() == 0.0) return 0.0;
  x.normalize();
  Eigen::Matrix3Xd y;
  double lambda = 0.0;
  for (int it = 0; it < 300; ++it) {
    honour_stop_request();  // 300 passes over a big net take a while
    apply_scaled(m, coef, at, tangent, x, y);
    lambda = x.cwiseProduct(y).sum();
    const double norm = y.norm();
    if (norm == 0.0) break;
    x = y / norm;
  }
  if (local_top > lambda) {
    x = local;
    return local_top;
  }
  return lambda;
}

double rayleigh(const Model& m, auto coef, const Eigen::Matrix3Xd* at, const Eigen::Matrix3Xd& x,
                bool tangent = false) {
  Eigen::Matrix3Xd y;
  apply_scaled(m, coef, at, tangent, x, y);
  return x.cwiseProduct(y).sum();
}

// Whether a method with stability polynomial R grows on the imaginary axis
// near 0 (|R(iy)|^2 > 1 for small y > 0), so that an undamped mode grows at
// any step: the sign of the lowest nonzero coefficient of |R(iy)|^2 - 1.
// (Explicit Euler: y^2; midpoint: y^4 / 4; RK4: -y^6 / 72.)
bool grows_on_imaginary_axis(const std::vector<double>& r) {
  // R(iy) = sum r_k i^k y^k; |R|^2 = (sum of the even terms)^2 + (sum of the odd terms)^2.
  const std::size_t n = r.size();
  std::vector<double> re(n, 0.0), im(n, 0.0), sq(2 * n, 0.0);
  for (std::size_t k = 0; k < n; ++k) ((k % 2 == 0) ? re : im)[k] = (k % 4 < 2 ? 1.0 : -1.0) * r[k];
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = 0; b < n; ++b) sq[a + b] += re[a] * re[b] + im[a] * im[b];
  sq[0] -= 1.0;
  for (const double c : sq)
    if (std::abs(c) > 1e-12) return c > 0.0;
  return false;
}

// The amplification of an explicit Runge-Kutta method at z: R(z) by Horner.
std::complex<double> amplification(const std::vector<double>& r, std::complex<double> z) {
  std::complex<double> acc = 0.0;
  for (std::size_t k = r.size(); k-- > 0;) acc = acc * z + r[k];
  return acc;
}

}  // namespace

namespace {

// An explicit method's stability: its polynomial, and whether it grows on
// the imaginary axis, found once per method.
struct RkRegion {
  std::vector<double> r;
  bool grows_on_axis = false;
};

bool in_region(const RkRegion& region, double h, double w2, double g) {
  const std::vector<double>& r = region.r;
  if (g == 0.0 && w2 > 0.0 && region.grows_on_axis) return false;
  const std::complex<double> disc = std::sqrt(std::complex<double>(g * g / 4.0 - w2, 0.0));
  for (int sign = -1; sign <= 1; sign += 2) {
    const std::complex<double> z = h * (-g / 2.0 + double(sign) * disc);
    if (std::abs(amplification(r, z)) > 1.0 + 1e-12) return false;
  }
  return true;
}

}  // namespace

bool rk_mode_stable(const std::vector<double>& r, double h, double w2, double g) {
  return in_region({r, grows_on_imaginary_axis(r)}, h, w2, g);
}

namespace {

// Is the linear mode x'' = -w2 x - g x' stable under `integ` at step h? Each
// kind of integrator from its own definition; an explicit Runge-Kutta
// method from its tableau's stability polynomial (`region`).
bool mode_stable(Integrator integ, const RkRegion& region, double h, double w2, double g) {
  switch (integrator_info(integ).kind) {
    case IntegratorKind::kImplicitEuler:
    case IntegratorKind::kLocalGlobal:
      return true;
    case IntegratorKind::kSymplecticEuler:
      return h * g <= 2.0 && h * h * w2 + 2.0 * h * g <= 4.0 + 1e-12;
    case IntegratorKind::kExplicitRK:
      break;
  }
  return in_region(region, h, w2, g);
}

double max_stable_dt(Integrator integ, const StabilityEstimate& e, double drag_rate) {
  const IntegratorInfo info = integrator_info(integ);
  if (info.kind == IntegratorKind::kImplicitEuler || info.kind == IntegratorKind::kLocalGlobal)
    return std::numeric_limits<double>::infinity();
  RkRegion region;
  if (info.kind == IntegratorKind::kExplicitRK) {
    region.r = stability_polynomial(*info.tableau);
    region.grows_on_axis = grows_on_imaginary_axis(region.r);
  }
  const auto mode_stable_at = [&](double h, double w2, double g) { return mode_stable(integ, region, h, w2, g); };
  // The top mode and softer modes down six decades, damping proportional to w2.
  auto stable = [&](double h) {
    if (e.omega2_max == 0.0) return mode_stable_at(h, 0.0, e.gamma_max + drag_rate);
    for (int k = 0; k <= 120; ++k) {
      const double w2 = e.omega2_max * std::pow(10.0, -k / 20.0);
      if (!mode_stable_at(h, w2, e.gamma_max * w2 / e.omega2_max + drag_rate)) return false;
    }
    return e.gamma_top == 0.0 || mode_stable_at(h, e.omega2_at_gamma_top, e.gamma_top + drag_rate);
  };
  if (e.omega2_max == 0.0 && e.gamma_max + drag_rate == 0.0) return std::numeric_limits<double>::infinity();
  double lo = 0.0, hi = 0.0;
  for (double h = 10.0; h > 1e-9; h /= 1.25)
    if (stable(h)) {
      lo = h;
      hi = h * 1.25;
      break;
    }
  if (lo == 0.0) return 0.0;
  for (int it = 0; it < 50; ++it) {
    const double mid = 0.5 * (lo + hi);
    (stable(mid) ? lo : hi) = mid;
  }
  return lo;
}

StabilityEstimate estimate_at(const Model& m, const Eigen::Matrix3Xd* at) {
  StabilityEstimate e;
  // The effects' linear parts: springs, dampers and drag.
  const LinearTerms terms = linear_terms(m);
  auto ks = [&](int kind) { return terms.stiffness_n_m[kind]; };
  auto kd = [&](int kind) { return terms.damper_n_s_m[kind]; };
  for (int k = 0; k < kSpringKinds; ++k) {
    if (m.springs[k].size() == 0) continue;
    e.max_stiffness_n_m = std::max(e.max_stiffness_n_m, ks(k));
    e.max_damper_n_s_m = std::max(e.max_damper_n_s_m, kd(k));
  }
  double max_mass = 0.0;
  e.min_mass_kg = std::numeric_limits<double>::infinity();
  for (Eigen::Index p = 0; p < m.mass_kg.size(); ++p)
    if (m.inv_mass[p] != 0.0) {
      e.min_mass_kg = std::min(e.min_mass_kg, m.mass_kg[p]);
      max_mass = std::max(max_mass, m.mass_kg[p]);
    }
  Eigen::Matrix3Xd mode;
  if (e.max_stiffness_n_m > 0.0) {
    e.omega2_max = top_eigen(m, ks, at, at != nullptr, mode);
    e.gamma_max = rayleigh(m, kd, at, mode);
    if (e.max_damper_n_s_m > 0.0) {
      Eigen::Matrix3Xd damping_mode;
      e.gamma_top = top_eigen(m, kd, at, false, damping_mode);
      e.omega2_at_gamma_top = rayleigh(m, ks, at, damping_mode, at != nullptr);
    }
  } else if (e.max_damper_n_s_m > 0.0) {
    e.gamma_max = top_eigen(m, kd, at, false, mode);
  }
  const double drag = terms.drag_n_s_m;
  const double drag_rate = max_mass > 0.0 ? drag / max_mass : 0.0;
  for (int i = 0; i < kIntegratorCount; ++i) e.max_dt_s[i] = max_stable_dt(static_cast<Integrator>(i), e, drag_rate);
  return e;
}

}  // namespace

StabilityEstimate estimate_stability(const Model& m) { return estimate_at(m, nullptr); }

StabilityEstimate estimate_stability(const Model& m, const State& s) { return estimate_at(m, &s.x); }

}  // namespace swish
