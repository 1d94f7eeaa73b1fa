#include "engine/effects/air_drag.hpp"

namespace swish {

void AirDrag::add_knot_forces(const Model& m, const State& s, ForceBuffers& buf, std::size_t begin,
                              std::size_t end) const {
  const auto b = static_cast<Eigen::Index>(begin), n = static_cast<Eigen::Index>(end - begin);
  buf.f.middleCols(b, n) -= m.air_drag_n_s_m * s.v.middleCols(b, n);
}

void AirDrag::count_work(const Model& /*m*/, const State& s, Profile& profile) const {
  profile.count(Effect::kAirDrag, s.x.cols());
}

void AirDrag::add_ball_forces(const Model& m, const State& s, ForceBuffers& buf, Profile& /*profile*/) const {
  for (Eigen::Index b = 0; b < s.bx.cols(); ++b) buf.bf.col(b) -= m.air_drag_n_s_m * s.bv.col(b);
}

void AirDrag::add_linear_terms(const Model& m, LinearTerms& terms) const { terms.drag_n_s_m += m.air_drag_n_s_m; }

}  // namespace swish
