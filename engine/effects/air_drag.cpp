#include "engine/effects/air_drag.hpp"

namespace swish {

void AirDrag::add_net_forces(const Model& m, const State& s, ForceBuffers& buf, Profile& profile) const {
  buf.f -= m.air_drag_n_s_m * s.v;
  profile.count(Effect::kAirDrag, s.x.cols());
}

void AirDrag::add_ball_forces(const Model& m, const State& s, ForceBuffers& buf, Profile& /*profile*/) const {
  for (Eigen::Index b = 0; b < s.bx.cols(); ++b) buf.bf.col(b) -= m.air_drag_n_s_m * s.bv.col(b);
}

void AirDrag::add_linear_terms(const Model& m, LinearTerms& terms) const { terms.drag_n_s_m += m.air_drag_n_s_m; }

}  // namespace swish
