#include "engine/energy.hpp"

#include "engine/derivative.hpp"
#include "engine/effects/gravity.hpp"
#include "engine/effects/springs.hpp"

namespace swish {

double ball_energy(const Model& m, const State& s, Eigen::Index b) {
  const Throw& t = m.throws[static_cast<std::size_t>(b)];
  return 0.5 * t.mass_kg * s.bv.col(b).squaredNorm() +
         0.5 * ball_inertia(t.mass_kg, t.radius_m) * s.bw.col(b).squaredNorm() +
         height_energy(m, t.mass_kg, s.bx.col(b));
}

Energy energy(const Model& m, const State& s) {
  Energy e;
  for (Eigen::Index p = 0; p < s.x.cols(); ++p)
    if (m.inv_mass[p] != 0.0) e.kinetic_j += 0.5 * m.mass_kg[p] * s.v.col(p).squaredNorm();
  for (Eigen::Index b = 0; b < s.bx.cols(); ++b) {
    const Throw& t = m.throws[static_cast<std::size_t>(b)];
    e.kinetic_j += 0.5 * t.mass_kg * s.bv.col(b).squaredNorm() +
                   0.5 * ball_inertia(t.mass_kg, t.radius_m) * s.bw.col(b).squaredNorm();
  }
  for (const auto& effect : m.forces) effect->add_energy(m, s, e);
  return e;
}

double spring_energy(const Model& m, const State& s) { return m.has(Effect::kSprings) ? elastic_energy(m, s) : 0.0; }

bool has_power_in(const Model& m) {
  for (const auto& effect : m.forces)
    if (effect->puts_power_in()) return true;
  return false;
}

double power_in(const Model& m, const State& s) {
  double watts = 0.0;
  for (const auto& effect : m.forces)
    if (effect->puts_power_in()) watts += effect->power_in(m, s);
  return watts;
}

}  // namespace swish
