#include "engine/thrower.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>

namespace swish {

double aimed_flight_s(const ThrowerSpec& spec, const Eigen::Vector3d& start) {
  const double down = -spec.gravity_m_s2.y();  // gravity's pull, m/s^2 (the scenes' +y is up)
  double t = spec.flight_s;
  if (!(t > 0.0)) {
    if (down > 0.0) {
      // Up from the start to the apex, then down to the target (drag aside).
      const double apex = std::max(start.y(), spec.target_m.y() + spec.apex_above_target_m);
      t = std::sqrt(2.0 * (apex - start.y()) / down) + std::sqrt(2.0 * (apex - spec.target_m.y()) / down);
    }
    if (!(t > 0.0)) t = 1.0;  // no gravity: a straight line in a second
  }
  return t;
}

Eigen::Vector3d aimed_velocity(const ThrowerSpec& spec, const Eigen::Vector3d& start) {
  const Eigen::Vector3d& g = spec.gravity_m_s2;
  const double t = aimed_flight_s(spec, start);
  const Eigen::Vector3d d = spec.target_m - start;
  const double k = spec.drag_n_s_m / spec.mass_kg;
  if (!(k * t > 1e-9)) return d / t - 0.5 * g * t;  // x(t) = x0 + v0 t + g t^2 / 2
  // m dv/dt = m g + F_w - c v: v(t) = u + (v0 - u) e^{-kt} with u = (m g + F_w) / c, so
  // x(t) = x0 + u t + (v0 - u) (1 - e^{-kt}) / k, linear in v0.
  const Eigen::Vector3d u = (spec.mass_kg * g + spec.drag_force_n) / spec.drag_n_s_m;
  return u + k * (d - u * t) / (1.0 - std::exp(-k * t));
}

Eigen::Vector3d flight_position(const ThrowerSpec& spec, const Eigen::Vector3d& start, const Eigen::Vector3d& velocity,
                                const Eigen::Vector3d& spin, double coefficient_kg, double seconds) {
  const double m = spec.mass_kg;
  auto accel = [&](const Eigen::Vector3d& v) -> Eigen::Vector3d {
    return spec.gravity_m_s2 + (spec.drag_force_n - spec.drag_n_s_m * v + coefficient_kg * spin.cross(v)) / m;
  };
  constexpr int kSteps = 1000;
  const double h = seconds / kSteps;
  Eigen::Vector3d x = start, v = velocity;
  for (int i = 0; i < kSteps; ++i) {
    const Eigen::Vector3d a1 = accel(v), v1 = v;
    const Eigen::Vector3d v2 = v + 0.5 * h * a1, a2 = accel(v2);
    const Eigen::Vector3d v3 = v + 0.5 * h * a2, a3 = accel(v3);
    const Eigen::Vector3d v4 = v + h * a3, a4 = accel(v4);
    x += h / 6.0 * (v1 + 2.0 * v2 + 2.0 * v3 + v4);
    v += h / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
  }
  return x;
}

std::vector<Throw> seeded_throws(const ThrowerSpec& spec) {
  std::mt19937 rng(spec.seed);
  // Integers lo..hi from the raw generator (not a distribution, whose output the
  // standard leaves to the library).
  auto pick = [&](int lo, int hi) { return lo + static_cast<int>(rng() % static_cast<unsigned>(hi - lo + 1)); };
  std::vector<Throw> out;
  for (int n = 0; n < spec.count; ++n) {
    Throw t;
    t.time_s = spec.first_s + n * spec.interval_s;
    if (spec.rule == ThrowRule::kShots) {
      // Uniform in the box, each axis from 32 raw bits.
      for (int d = 0; d < 3; ++d)
        t.position_m[d] =
            spec.from_lo[d] + (spec.from_hi[d] - spec.from_lo[d]) * (static_cast<double>(rng()) / 4294967296.0);
    } else {
      const int a = pick(5, 9), b = pick(5, 9), c = pick(0, 4);
      t.position_m = spec.aim_m + Eigen::Vector3d(a, b, c);
    }
    ThrowerSpec aim = spec;
    if (spec.rule == ThrowRule::kShots && spec.target_spread_m > 0.0)
      for (int d : {0, 2})
        aim.target_m[d] += spec.target_spread_m * (2.0 * (static_cast<double>(rng()) / 4294967296.0) - 1.0);
    t.velocity_m_s = spec.rule == ThrowRule::kReference ? Eigen::Vector3d((spec.aim_m - 2.0 * t.position_m) * 2.0)
                                                        : aimed_velocity(aim, t.position_m);
    t.radius_m = spec.radius_m;
    t.mass_kg = spec.mass_kg;
    out.push_back(t);
  }
  return out;
}

}  // namespace swish
