#include "engine/derivative.hpp"

namespace swish {

void accumulate_forces(const Model& m, const State& s, ForceBuffers& buf, Profile& profile) {
  buf.f.setZero(3, s.x.cols());
  buf.bf.setZero(3, s.bx.cols());
  buf.btau.setZero(3, s.bx.cols());
  for (const auto& effect : m.forces) {
    effect->add_net_forces(m, s, buf, profile);
    effect->add_ball_forces(m, s, buf, profile);
  }
}

void evaluate(const Model& m, const State& s, Rate& out, ForceBuffers& buf, Profile& profile) {
  ++profile.derivative_evaluations;
  accumulate_forces(m, s, buf, profile);
  out.resize_like(s);
  out.x = s.v;
  out.v.noalias() = buf.f * m.inv_mass.asDiagonal();
  const Eigen::Index nb = s.bx.cols();
  out.bx = s.bv;
  for (Eigen::Index b = 0; b < nb; ++b) {
    const Throw& t = m.throws[static_cast<std::size_t>(b)];
    out.bv.col(b) = buf.bf.col(b) / t.mass_kg;
    out.bw.col(b) = buf.btau.col(b) / ball_inertia(t.mass_kg, t.radius_m);
    out.bq.col(b) = quaternion_rate(s.bq.col(b), s.bw.col(b));
  }
}

}  // namespace swish
