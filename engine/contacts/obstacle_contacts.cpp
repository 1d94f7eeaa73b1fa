// Balls and knots against the static obstacles: each contact found by the
// obstacle's one query (nearest_surface), answered as the ground answers its
// own, with the obstacle's restitution and friction.

#include <algorithm>
#include <cmath>

#include "engine/contacts/collision_pairs.hpp"
#include "engine/energy.hpp"

namespace swish {

// Every ball against every obstacle: a bounce, rest and friction on its
// surface (ball_on_surface). No force effect holds a ball up against an
// obstacle (as BallGround does on the ground), so the load that presses it
// there arrives as the step's approach, and the normal impulse that stops
// it is all the contact bore.
void ball_obstacles(const Model& m, State& s, Profile& profile) {
  std::int64_t visited = 0;
  for (Eigen::Index b = 0; b < s.bx.cols(); ++b) {
    const BallBody ball = ball_body(m, b);
    for (const Obstacle& o : m.obstacles) {
      SurfacePoint sp;
      // Within the tolerance, or sunk in as far as the step could take it.
      const double reach = ball.radius + m.epsilon_m + 2.0 * m.dt_s * s.bv.col(b).norm();
      if (!nearest_surface(o, s.bx.col(b), reach, &sp, &visited) || sp.distance >= ball.radius + m.epsilon_m) continue;
      const SurfaceContact c{sp.normal, sp.distance - ball.radius, o.restitution, o.friction,
                             m.ground_rolling_resistance};
      ball_on_surface(m, s, ball, c, 0.0, profile);
    }
  }
  profile.count(Effect::kBallObstacle, s.bx.cols() * static_cast<Eigen::Index>(m.obstacles.size()) + visited);
}

// Free knots against every obstacle: an approaching knot bounces with the
// obstacle's restitution (or stops, below the rest speed), its slide slowed
// by Coulomb friction bounded by what the contact bore (the bounce and the
// knot's weight into the surface for the step); a knot sunk in is put back
// on the surface, what that does to the springs counted with the lift.
void net_obstacles(const Model& m, State& s, Profile& profile) {
  bool lifted = false;
  double springs_before = 0.0;
  std::int64_t visited = 0;
  const Vec3 g = m.has(Effect::kGravity) ? m.gravity_m_s2 : Vec3::Zero();
  // The net's box, grown by the farthest reach: an obstacle whose own box
  // it does not meet is not asked about each knot (a mesh under the net).
  if (s.x.cols() == 0) return;
  const double reach_all = m.epsilon_m + 2.0 * m.dt_s * std::sqrt(s.v.colwise().squaredNorm().maxCoeff());
  const Vec3 net_lo = s.x.rowwise().minCoeff().array() - reach_all;
  const Vec3 net_hi = s.x.rowwise().maxCoeff().array() + reach_all;
  for (const Obstacle& o : m.obstacles) {
    Vec3 lo, hi;
    obstacle_bounds(o, &lo, &hi);
    if ((net_hi.array() < lo.array()).any() || (net_lo.array() > hi.array()).any()) continue;
    for (Eigen::Index p = 0; p < s.x.cols(); ++p) {
      if (m.inv_mass[p] == 0.0) continue;
      SurfacePoint sp;
      // Within the tolerance, or sunk in as far as the step could take it
      // (a solid's inside is found from its nearest surface point).
      const double reach = m.epsilon_m + 2.0 * m.dt_s * s.v.col(p).norm();
      if (!nearest_surface(o, s.x.col(p), reach, &sp, &visited) || sp.distance >= m.epsilon_m) continue;
      const Vec3& n = sp.normal;
      const double vn = s.v.col(p).dot(n);
      double bore = m.dt_s * std::max(0.0, -g.dot(n));
      if (vn < 0.0) {
        const double dv = -vn < m.rest_speed_m_s ? -vn : -(1.0 + o.restitution) * vn;
        s.v.col(p) += dv * n;
        bore += dv;
        ++profile.contacts;
      }
      const Vec3 slide = s.v.col(p) - s.v.col(p).dot(n) * n;
      const double speed = slide.norm();
      if (speed > 0.0 && vn <= 0.0) s.v.col(p) -= (std::min(speed, o.friction * bore) / speed) * slide;
      if (sp.distance < 0.0) {
        if (!lifted) springs_before = spring_energy(m, s);
        lifted = true;
        profile.projected_j += lift_energy(m, m.mass_kg[p], -sp.distance * n);
        s.x.col(p) -= sp.distance * n;
      }
    }
  }
  if (lifted) profile.projected_j += spring_energy(m, s) - springs_before;
  profile.count(Effect::kNetObstacle, s.x.cols() * static_cast<Eigen::Index>(m.obstacles.size()) + visited);
}

}  // namespace swish
