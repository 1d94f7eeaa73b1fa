#include "engine/effects/net_ground.hpp"

#include <algorithm>

namespace swish {

namespace {

// f_c = -(N.f) N when N.f < 0, and friction of magnitude k_f (-N.f) against
// the sliding velocity, taken from the force before the contact cancels it.
// (The reference multiplies by v_t itself, which is not a force; we use
// Coulomb's direction v_t/|v_t|, regularised below 1 cm/s.)
inline void ground_contact(double friction, const Eigen::Vector3d& v_slide, Eigen::Ref<Eigen::Vector3d> f) {
  const double fn = f.y();
  if (fn >= 0.0) return;
  f.y() = 0.0;
  Eigen::Vector3d vt(v_slide.x(), 0.0, v_slide.z());
  const double speed = vt.norm();
  f += (-friction * -fn / std::max(speed, kFrictionRegularization_m_s)) * vt;
}

}  // namespace

void NetGround::add_knot_forces(const Model& m, const State& s, ForceBuffers& buf, std::size_t begin,
                                std::size_t end) const {
  const double reach = m.ground_y_m + m.epsilon_m;
  for (auto p = static_cast<Eigen::Index>(begin); p < static_cast<Eigen::Index>(end); ++p)
    if (s.x(1, p) < reach && s.v(1, p) <= 0.0) ground_contact(m.friction, s.v.col(p), buf.f.col(p));
}

void NetGround::count_work(const Model& /*m*/, const State& s, Profile& profile) const {
  profile.count(Effect::kNetGround, s.x.cols());
}

}  // namespace swish
