// Balls against the frame's capsules (rim and legs): a bounce off the
// closest point of the capsule's axis, pushed out when sunk in.

#include "engine/contacts/collision_pairs.hpp"
#include "engine/contacts/contact_response.hpp"
#include "engine/geometry.hpp"

namespace swish {

// Every ball against every capsule.
void ball_frame(const Model& m, State& s, Profile& profile) {
  const bool spin = m.has(Effect::kBallSpin);
  for (Eigen::Index b = 0; b < s.bx.cols(); ++b) {
    const BallBody ball = ball_body(m, b);
    for (const Capsule& cap : m.capsules) {
      const Vec3 c = s.bx.col(b);
      const Vec3 p = cap.a + closest_on_segment(cap.a, cap.b, c) * (cap.b - cap.a);
      const Vec3 d = c - p;
      const double reach = ball.radius + cap.radius_m;
      const double dist = d.norm();
      if (dist >= reach + m.epsilon_m || dist <= 0.0) continue;
      const Vec3 n = d / dist;
      const double vn = s.bv.col(b).dot(n);
      if (vn < 0.0) {
        const double jn = normal_impulse(vn, ball.w, m.ball_restitution, m.rest_speed_m_s);
        Vec3 impulse = jn * n;
        if (spin) impulse += friction_impulse(ball, contact_slide(s, ball, n, Vec3::Zero()), 0.0, jn, m.ball_friction);
        apply_ball_impulse(s, ball, n, impulse);
        ++profile.contacts;
      }
      if (dist < reach) {
        profile.projected_j += lift_energy(m, 1.0 / ball.w, (reach - dist) * n);
        s.bx.col(b) += (reach - dist) * n;
      }
    }
  }
  profile.count(Effect::kBallFrame, s.bx.cols() * static_cast<Eigen::Index>(m.capsules.size()));
}

}  // namespace swish
