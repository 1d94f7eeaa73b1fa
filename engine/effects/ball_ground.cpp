#include "engine/effects/ball_ground.hpp"

#include <algorithm>

namespace swish {

void BallGround::add_ball_forces(const Model& m, const State& s, ForceBuffers& buf, Profile& profile) const {
  const Eigen::Index nb = s.bx.cols();
  if (nb == 0) return;
  for (Eigen::Index b = 0; b < nb; ++b) {
    const double r = m.throws[static_cast<std::size_t>(b)].radius_m;
    if (s.bx(1, b) - r >= m.ground_y_m + m.epsilon_m || s.bv(1, b) > 0.0) continue;
    buf.bf(1, b) = std::max(0.0, buf.bf(1, b));
  }
  profile.count(Effect::kBallGround, nb);
}

}  // namespace swish
