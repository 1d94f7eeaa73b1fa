#include "engine/effects/springs.hpp"

#include "engine/effects/spring_pass.hpp"
#include "engine/energy.hpp"

namespace swish {

void Springs::add_net_forces(const Model& m, const State& s, ForceBuffers& buf, Profile& profile) const {
  // With the dampers on, this pass carries their term too: each spring is read once.
  spring_pass(m, s, true, m.has(Effect::kDampers), buf, profile);
}

void Springs::add_knot_forces(const Model& m, const State& /*s*/, ForceBuffers& buf, std::size_t begin,
                              std::size_t end) const {
  gather_spring_range(m, buf, begin, end);
}

void Springs::count_work(const Model& m, const State& /*s*/, Profile& profile) const {
  count_spring_work(m, true, m.has(Effect::kDampers), profile);
}

void Springs::add_linear_terms(const Model& m, LinearTerms& terms) const {
  terms.stiffness = true;
  for (int k = 0; k < kSpringKinds; ++k) terms.stiffness_n_m[k] += m.springs[k].stiffness_n_m;
}

double elastic_energy(const Model& m, const State& s) {
  double sum = 0.0;
  for (const SpringSet& set : m.springs)
    for (std::size_t k = 0; k < set.size(); ++k) {
      const double stretch = (s.x.col(set.i[k]) - s.x.col(set.j[k])).norm() - set.rest_m[k];
      sum += 0.5 * set.stiffness_n_m * stretch * stretch;
    }
  return sum;
}

void Springs::add_energy(const Model& m, const State& s, Energy& e) const { e.spring_j += elastic_energy(m, s); }

}  // namespace swish
