#pragma once
// Dampers: a dashpot along each spring, F_i = -kd ((v_i - v_j) . u) u with
// u = d/|d|, one coefficient per spring kind. It only takes energy out. The
// spring pass (spring_pass.hpp) sums this law with the springs' in one read
// of each spring.

#include "engine/effects/effect.hpp"

namespace swish {

// The law's part of the force on i along d, per unit |d| (before the 1/|d|
// that turns it into a vector): -kd (dv . d) / |d|.
inline double dashpot_term(double kd, double dv_dot_d, double inv_l) { return -kd * dv_dot_d * inv_l; }

class Dampers final : public KnotForceEffect {
 public:
  // The spring pass applies the force (with the springs', when they are on).
  Effect id() const override { return Effect::kDampers; }
  void add_net_forces(const Model& m, const State& s, ForceBuffers& buf, Profile& profile) const override;
  // The gather of the spring pass's forces (split_spring_pass) onto knots [begin, end).
  void add_knot_forces(const Model& m, const State& s, ForceBuffers& buf, std::size_t begin,
                       std::size_t end) const override;
  void count_work(const Model& m, const State& s, Profile& profile) const override;
  void add_linear_terms(const Model& m, LinearTerms& terms) const override;
};

}  // namespace swish
