#pragma once
// Springs: Hooke's law along each spring of the net, F_i = -ks (|d| - L0) d/|d|
// with d = x_i - x_j and F_j = -F_i, one stiffness per spring kind, and the
// elastic energy 1/2 ks (|d| - L0)^2. A zero-length spring has no direction
// and exerts nothing. The spring pass (spring_pass.hpp) sums this law with
// the dampers' in one read of each spring.

#include "engine/effects/effect.hpp"

namespace swish {

// The law's part of the force on i along d, per unit |d|, before the 1/|d|
// that turns it into a vector: -ks (l - L0).
inline double hooke_term(double ks, double l, double rest_m) { return -ks * (l - rest_m); }

// The elastic energy of all the net's springs, J.
double elastic_energy(const Model& m, const State& s);

class Springs final : public KnotForceEffect {
 public:
  // The spring pass applies the force (with the dampers', when they are on).
  Effect id() const override { return Effect::kSprings; }
  void add_net_forces(const Model& m, const State& s, ForceBuffers& buf, Profile& profile) const override;
  // The gather of the spring pass's forces (split_spring_pass) onto knots [begin, end).
  void add_knot_forces(const Model& m, const State& s, ForceBuffers& buf, std::size_t begin,
                       std::size_t end) const override;
  void count_work(const Model& m, const State& s, Profile& profile) const override;
  void add_linear_terms(const Model& m, LinearTerms& terms) const override;
  void add_energy(const Model& m, const State& s, Energy& e) const override;
};

}  // namespace swish
