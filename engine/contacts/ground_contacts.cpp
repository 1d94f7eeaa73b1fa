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

// A ball within epsilon of a static surface (normal n, the ball's gap to
// it): a bounce (or a stop, below the rest speed) when it approaches, pushed
// out when sunk in; then Coulomb friction and rolling resistance as
// impulses bounded by what the surface bore over the step (the bounce's
// impulse and the load `load_n` along -n for dt): an impulse can take out
// the whole slip in one step, so a ball comes to rest at any step instead
// of creeping below a regularisation speed.
void ball_on_surface(const Model& m, State& s, const BallBody& ball, const SurfaceContact& c, double load_n,
                     Profile& profile) {
  const Eigen::Index b = ball.b;
  const Vec3& n = c.normal;
  const double vn = s.bv.col(b).dot(n);
  double support = vn <= 0.0 ? m.dt_s * std::max(0.0, load_n) : 0.0;
  if (vn < 0.0) {
    const double jn = normal_impulse(vn, ball.w, c.restitution, m.rest_speed_m_s);
    apply_ball_impulse(s, ball, n, jn * n);
    support += jn;
    ++profile.contacts;
  }
  if (support > 0.0) {
    const bool spin = m.has(Effect::kBallSpin);
    Vec3 stop;
    if (spin && stop_if_it_can(s, ball, n, Vec3::Zero(), 0.0, support, c.friction, c.rolling_resistance, &stop)) {
      // at rest
    } else if (spin) {
      if (c.rolling_resistance > 0.0) roll_against(s, ball, n, c.rolling_resistance * ball.radius * support);
      apply_ball_impulse(s, ball, n,
                         friction_impulse(ball, contact_slide(s, ball, n, Vec3::Zero()), 0.0, support, c.friction));
    } else {
      const Vec3 slide = s.bv.col(b) - s.bv.col(b).dot(n) * n;
      const double speed = slide.norm();
      if (speed > 0.0) s.bv.col(b) -= (std::min(speed, ball.w * c.friction * support) / speed) * slide;
    }
  }
  if (c.gap < 0.0) {
    profile.projected_j += lift_energy(m, 1.0 / ball.w, -c.gap * n);
    s.bx.col(b) -= c.gap * n;
  }
}

// A ball within epsilon of the ground: ball_on_surface with the ground's
// normal, the balls' restitution and friction, the ground's rolling
// resistance.
void ball_ground(const Model& m, State& s, Profile& profile) {
  ForceBuffers loads;  // taken when the first ball rests on the ground
  bool have_loads = false;
  for (Eigen::Index b = 0; b < s.bx.cols(); ++b) {
    const BallBody ball = ball_body(m, b);
    const double gap = s.bx(1, b) - ball.radius - m.ground_y_m;
    if (gap >= m.epsilon_m) continue;
    if (s.bv(1, b) <= 0.0 && !have_loads) {
      ball_loads(m, s, loads);
      have_loads = true;
    }
    const SurfaceContact c{Vec3(0.0, 1.0, 0.0), gap, m.ball_restitution, m.ball_friction, m.ground_rolling_resistance};
    ball_on_surface(m, s, ball, c, have_loads ? -loads.bf(1, b) : 0.0, profile);
  }
  profile.count(Effect::kBallGround, s.bx.cols());
}

}  // namespace swish
