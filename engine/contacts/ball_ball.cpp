// Balls against each other: restitution along the line of centres,
// friction spinning them when ball_spin is on; overlap pushed apart.

#include <cmath>

#include "engine/contacts/collision_pairs.hpp"
#include "engine/contacts/contact_response.hpp"

namespace swish {

// Every pair of balls within epsilon and approaching.
void ball_ball(const Model& m, State& s, Profile& profile) {
  const bool spin = m.has(Effect::kBallSpin);
  const Eigen::Index nb = s.bx.cols();
  for (Eigen::Index a = 0; a < nb; ++a)
    for (Eigen::Index c = a + 1; c < nb; ++c) {
      const BallBody A = ball_body(m, a), C = ball_body(m, c);
      const Vec3 d = s.bx.col(a) - s.bx.col(c);
      const double reach = A.radius + C.radius + m.epsilon_m;
      const double dist2 = d.squaredNorm();
      if (dist2 >= reach * reach) continue;
      const double dist = std::sqrt(dist2);
      // Coincident centres have no normal; pick +y so they part deterministically.
      const Vec3 n = dist > 0.0 ? Vec3(d / dist) : Vec3(0.0, 1.0, 0.0);
      const double vn = (s.bv.col(a) - s.bv.col(c)).dot(n);
      if (vn < 0.0) {
        const double jn = normal_impulse(vn, A.w + C.w, m.ball_restitution, m.rest_speed_m_s);
        Vec3 impulse = jn * n;
        if (spin) {
          // Slide of A's contact point against C's, both spinning.
          const Vec3 vc_other = s.bv.col(c) + s.bw.col(c).cross(C.radius * n);
          const double w_other = C.w + C.radius * C.radius / C.inertia;
          impulse += friction_impulse(A, contact_slide(s, A, n, vc_other), w_other, jn, m.ball_friction);
        }
        apply_ball_impulse(s, A, n, impulse);
        apply_ball_impulse(s, C, -n, -impulse);
        ++profile.contacts;
      }
      const double depth = A.radius + C.radius - dist;
      if (depth > 0.0) {
        const Vec3 move_a = depth * A.w / (A.w + C.w) * n, move_c = -depth * C.w / (A.w + C.w) * n;
        profile.projected_j += lift_energy(m, 1.0 / A.w, move_a) + lift_energy(m, 1.0 / C.w, move_c);
        s.bx.col(a) += move_a;
        s.bx.col(c) += move_c;
      }
    }
  profile.count(Effect::kBallBall, nb * (nb - 1) / 2);
}

}  // namespace swish
