#include "engine/effects/gravity.hpp"

#include "engine/energy.hpp"

namespace swish {

void Gravity::add_knot_forces(const Model& m, const State& /*s*/, ForceBuffers& buf, std::size_t begin,
                              std::size_t end) const {
  const auto b = static_cast<Eigen::Index>(begin), n = static_cast<Eigen::Index>(end - begin);
  buf.f.middleCols(b, n).noalias() += m.gravity_m_s2 * m.mass_kg.segment(b, n).transpose();
}

void Gravity::count_work(const Model& /*m*/, const State& s, Profile& profile) const {
  profile.count(Effect::kGravity, s.x.cols());
}

void Gravity::add_ball_forces(const Model& m, const State& s, ForceBuffers& buf, Profile& /*profile*/) const {
  for (Eigen::Index b = 0; b < s.bx.cols(); ++b)
    buf.bf.col(b) += m.throws[static_cast<std::size_t>(b)].mass_kg * m.gravity_m_s2;
}

double height_energy(const Model& m, double mass_kg, const Eigen::Vector3d& x) {
  if (!m.has(Effect::kGravity)) return 0.0;
  return -mass_kg * m.gravity_m_s2.dot(x - Eigen::Vector3d(0.0, m.ground_y_m, 0.0));
}

void Gravity::add_energy(const Model& m, const State& s, Energy& e) const {
  // Free knots, then balls, in order: one sum.
  for (Eigen::Index p = 0; p < s.x.cols(); ++p)
    if (m.inv_mass[p] != 0.0) e.gravitational_j += height_energy(m, m.mass_kg[p], s.x.col(p));
  for (Eigen::Index b = 0; b < s.bx.cols(); ++b)
    e.gravitational_j += height_energy(m, m.throws[static_cast<std::size_t>(b)].mass_kg, s.bx.col(b));
}

}  // namespace swish
