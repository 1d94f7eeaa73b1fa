// Contacts with the ground plane: the net's knots, and the balls (bounce,
// rest, Coulomb friction and rolling resistance bounded by the load).

#include <algorithm>
#include <cmath>

#include "engine/contacts/collision_pairs.hpp"
#include "engine/contacts/contact_response.hpp"
#include "engine/effects/effect.hpp"
#include "engine/energy.hpp"

namespace swish {

namespace {

// The forces on the balls of every force effect but the ground's own, into
// buf.bf: what presses each ball on the ground while the derivative cancels
// it. A ball's force depends on its own state only, so taken once for all
// balls before the stage moves any, each ball's is what it was before its turn.
void ball_loads(const Model& m, const State& s, ForceBuffers& buf) {
  buf.bf.setZero(3, s.bx.cols());
  buf.btau.setZero(3, s.bx.cols());
  Profile scratch;
  for (const auto& effect : m.forces)
    if (effect->id() != Effect::kBallGround) effect->add_ball_forces(m, s, buf, scratch);
}

}  // namespace

// Particles and the ground plane: reflect the approaching normal velocity with
// restitution, and project any particle below the plane back onto it.
void net_ground(const Model& m, State& s, Profile& profile) {
  const double reach = m.ground_y_m + m.epsilon_m;
  // Free knots found below the ground are put back on it; what that does to
  // the springs is counted with the lift (rare: a net thrown down hard, or
  // starting below the ground), the springs' energy taken before the first.
  bool lifted = false;
  double springs_before = 0.0;
  for (Eigen::Index p = 0; p < s.x.cols(); ++p) {
    if (m.inv_mass[p] == 0.0 || s.x(1, p) >= reach) continue;
    if (s.v(1, p) < 0.0) {
      s.v(1, p) = -s.v(1, p) < m.rest_speed_m_s ? 0.0 : -m.restitution * s.v(1, p);
      ++profile.contacts;
    }
    if (s.x(1, p) < m.ground_y_m) {
      if (!lifted) springs_before = spring_energy(m, s);
      lifted = true;
      profile.projected_j += lift_energy(m, m.mass_kg[p], Vec3(0.0, m.ground_y_m - s.x(1, p), 0.0));
      s.x(1, p) = m.ground_y_m;
    }
  }
  if (lifted) profile.projected_j += spring_energy(m, s) - springs_before;
  profile.count(Effect::kNetGround, s.x.cols());
}

// A ball within epsilon of the ground: a bounce (or a stop, below the rest
// speed) when it approaches, pushed out when below; then Coulomb friction
// and rolling resistance as impulses bounded by what the ground bore over
// the step (the bounce's impulse and the load for dt): an impulse can take
// out the whole slip in one step, so a ball comes to rest at any step
// instead of creeping below a regularisation speed.
void ball_ground(const Model& m, State& s, Profile& profile) {
  const bool spin = m.has(Effect::kBallSpin);
  const Vec3 n(0.0, 1.0, 0.0);
  ForceBuffers loads;  // taken when the first ball rests on the ground
  bool have_loads = false;
  for (Eigen::Index b = 0; b < s.bx.cols(); ++b) {
    const BallBody ball = ball_body(m, b);
    const double gap = s.bx(1, b) - ball.radius - m.ground_y_m;
    if (gap >= m.epsilon_m) continue;
    const double vn = s.bv(1, b);
    if (vn <= 0.0 && !have_loads) {
      ball_loads(m, s, loads);
      have_loads = true;
    }
    double support = vn <= 0.0 ? m.dt_s * std::max(0.0, -loads.bf(1, b)) : 0.0;
    if (vn < 0.0) {
      const double jn = normal_impulse(vn, ball.w, m.ball_restitution, m.rest_speed_m_s);
      apply_ball_impulse(s, ball, n, jn * n);
      support += jn;
      ++profile.contacts;
    }
    if (support > 0.0) {
      Vec3 stop;
      if (spin &&
          stop_if_it_can(s, ball, n, Vec3::Zero(), 0.0, support, m.ball_friction, m.ground_rolling_resistance, &stop)) {
        // at rest
      } else if (spin) {
        if (m.ground_rolling_resistance > 0.0)
          roll_against(s, ball, n, m.ground_rolling_resistance * ball.radius * support);
        apply_ball_impulse(
            s, ball, n, friction_impulse(ball, contact_slide(s, ball, n, Vec3::Zero()), 0.0, support, m.ball_friction));
      } else {
        const Vec3 slide(s.bv(0, b), 0.0, s.bv(2, b));
        const double speed = slide.norm();
        if (speed > 0.0) s.bv.col(b) -= (std::min(speed, ball.w * m.ball_friction * support) / speed) * slide;
      }
    }
    if (gap < 0.0) {
      profile.projected_j += lift_energy(m, 1.0 / ball.w, Vec3(0.0, -gap, 0.0));
      s.bx(1, b) -= gap;
    }
  }
  profile.count(Effect::kBallGround, s.bx.cols());
}

}  // namespace swish
