#include "engine/effects/wind.hpp"

namespace swish {

void Wind::add_knot_forces(const Model& m, const State& s, ForceBuffers& buf, std::size_t begin,
                           std::size_t end) const {
  const auto b = static_cast<Eigen::Index>(begin), n = static_cast<Eigen::Index>(end - begin);
  buf.f.middleCols(b, n).colwise() += m.wind_drag_n_s_m * m.wind_m_s;
  buf.f.middleCols(b, n) -= m.wind_drag_n_s_m * s.v.middleCols(b, n);
}

void Wind::count_work(const Model& /*m*/, const State& s, Profile& profile) const {
  profile.count(Effect::kWind, s.x.cols());
}

void Wind::add_ball_forces(const Model& m, const State& s, ForceBuffers& buf, Profile& /*profile*/) const {
  for (Eigen::Index b = 0; b < s.bx.cols(); ++b) buf.bf.col(b) += m.wind_drag_n_s_m * (m.wind_m_s - s.bv.col(b));
}

void Wind::add_linear_terms(const Model& m, LinearTerms& terms) const { terms.drag_n_s_m += m.wind_drag_n_s_m; }

double Wind::power_in(const Model& m, const State& s) const {
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  for (Eigen::Index p = 0; p < s.x.cols(); ++p)
    if (m.inv_mass[p] != 0.0) v += s.v.col(p);
  for (Eigen::Index b = 0; b < s.bv.cols(); ++b) v += s.bv.col(b);
  return m.wind_drag_n_s_m * m.wind_m_s.dot(v);
}

}  // namespace swish
