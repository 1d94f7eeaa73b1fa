#include "engine/effects/magnus.hpp"

namespace swish {

void MagnusLift::add_ball_forces(const Model& /*m*/, const State& s, ForceBuffers& buf, Profile& profile) const {
  for (Eigen::Index b = 0; b < s.bx.cols(); ++b) buf.bf.col(b) += coefficient_kg * s.bw.col(b).cross(s.bv.col(b));
  profile.count(Effect::kMagnus, s.bx.cols());
}

}  // namespace swish
