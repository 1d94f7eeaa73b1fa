#include "engine/effects/dampers.hpp"

#include "engine/effects/spring_pass.hpp"

namespace swish {

void Dampers::add_net_forces(const Model& m, const State& s, ForceBuffers& buf, Profile& profile) const {
  // With the springs on, their pass has applied this law already.
  if (!m.has(Effect::kSprings)) spring_pass(m, s, false, true, buf, profile);
}

void Dampers::add_knot_forces(const Model& m, const State& /*s*/, ForceBuffers& buf, std::size_t begin,
                              std::size_t end) const {
  if (!m.has(Effect::kSprings)) gather_spring_range(m, buf, begin, end);
}

void Dampers::count_work(const Model& m, const State& /*s*/, Profile& profile) const {
  if (!m.has(Effect::kSprings)) count_spring_work(m, false, true, profile);
}

void Dampers::add_linear_terms(const Model& m, LinearTerms& terms) const {
  terms.damping = true;
  for (int k = 0; k < kSpringKinds; ++k) terms.damper_n_s_m[k] += m.springs[k].damper_n_s_m;
}

}  // namespace swish
