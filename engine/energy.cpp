#include "energy.hpp"

#include "derivative.hpp"

namespace swish {

namespace {
double height_energy(const Model& m, double mass, const Eigen::Vector3d& x) {
  if (!m.has(Effect::kGravity)) return 0.0;
  return -mass * m.gravity_m_s2.dot(x - Eigen::Vector3d(0.0, m.ground_y_m, 0.0));
}
}  // namespace

double ball_energy(const Model& m, const State& s, Eigen::Index b) {
  const Throw& t = m.throws[static_cast<std::size_t>(b)];
  return 0.5 * t.mass_kg * s.bv.col(b).squaredNorm() +
         0.5 * ball_inertia(t.mass_kg, t.radius_m) * s.bw.col(b).squaredNorm() +
         height_energy(m, t.mass_kg, s.bx.col(b));
}

Energy energy(const Model& m, const State& s) {
  Energy e;
  for (Eigen::Index p = 0; p < s.x.cols(); ++p) {
    if (m.inv_mass[p] == 0.0) continue;
    e.kinetic_j += 0.5 * m.mass_kg[p] * s.v.col(p).squaredNorm();
    e.gravitational_j += height_energy(m, m.mass_kg[p], s.x.col(p));
  }
  for (Eigen::Index b = 0; b < s.bx.cols(); ++b) {
    const Throw& t = m.throws[static_cast<std::size_t>(b)];
    e.kinetic_j += 0.5 * t.mass_kg * s.bv.col(b).squaredNorm() +
                   0.5 * ball_inertia(t.mass_kg, t.radius_m) * s.bw.col(b).squaredNorm();
    e.gravitational_j += height_energy(m, t.mass_kg, s.bx.col(b));
  }
  e.spring_j = spring_energy(m, s);
  return e;
}

double spring_energy(const Model& m, const State& s) {
  double sum = 0.0;
  if (m.has(Effect::kSprings))
    for (const SpringSet& set : m.springs)
      for (std::size_t k = 0; k < set.size(); ++k) {
        const double stretch = (s.x.col(set.i[k]) - s.x.col(set.j[k])).norm() - set.rest_m[k];
        sum += 0.5 * set.stiffness_n_m * stretch * stretch;
      }
  return sum;
}

double wind_power(const Model& m, const State& s) {
  if (!m.has(Effect::kWind)) return 0.0;
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  for (Eigen::Index p = 0; p < s.x.cols(); ++p)
    if (m.inv_mass[p] != 0.0) v += s.v.col(p);
  for (Eigen::Index b = 0; b < s.bv.cols(); ++b) v += s.bv.col(b);
  return m.wind_drag_n_s_m * m.wind_m_s.dot(v);
}

}  // namespace swish
