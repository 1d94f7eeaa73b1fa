#include "engine/contacts/held_friction.hpp"

namespace swish {

bool held_friction(const Model& m, State& s, const std::vector<HeldContact>& contacts, NetSupport& support,
                   Eigen::Matrix3Xd& reaction) {
  if (!m.has(Effect::kBallSpin) || contacts.empty()) return false;
  reaction.setZero(3, static_cast<Eigen::Index>(m.n_particles()));
  bool any = false;
  for (Eigen::Index ball_index = 0; ball_index < s.bx.cols(); ++ball_index) {
    const BallBody ball = ball_body(m, ball_index);
    support.clear();
    for (const HeldContact& ct : contacts) {
      if (ct.ball != ball_index || !(ct.impulse > 0.0)) continue;
      Eigen::Vector3d vp = Eigen::Vector3d::Zero();
      double wk[3];
      for (int k = 0; k < ct.n; ++k) {
        const auto i = static_cast<std::size_t>(k);
        vp += ct.w[i] * s.v.col(ct.knot[i]);
        wk[k] = ct.w[i] * m.inv_mass[ct.knot[i]];
      }
      Eigen::Vector3d j;
      if (!stop_if_it_can(s, ball, ct.normal, vp, ct.mobility, ct.impulse, m.ball_friction, m.net_rolling_resistance,
                          &j)) {
        j = friction_impulse(ball, contact_slide(s, ball, ct.normal, vp), ct.mobility, ct.impulse, m.ball_friction);
        roll_against(s, ball, ct.normal, m.net_rolling_resistance * ball.radius * ct.impulse);
        apply_ball_impulse(s, ball, ct.normal, j);
      }
      for (int k = 0; k < ct.n; ++k)
        reaction.col(ct.knot[static_cast<std::size_t>(k)]) -= ct.w[static_cast<std::size_t>(k)] * j;
      any = any || j.squaredNorm() > 0.0;
      support.add(ct.knot.data(), wk, ct.n, ct.impulse, vp, Eigen::Vector3d::Zero(), ct.normal);
    }
    any = stop_on_net(m, s, ball, support, &reaction).squaredNorm() > 0.0 || any;
  }
  return any;
}

}  // namespace swish
