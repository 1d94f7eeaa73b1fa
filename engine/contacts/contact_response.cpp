#include "engine/contacts/contact_response.hpp"

#include <algorithm>

#include "engine/derivative.hpp"

namespace swish {

using Vec3 = Eigen::Vector3d;

BallBody ball_body(const Model& m, Eigen::Index b) {
  const Throw& t = m.throws[static_cast<std::size_t>(b)];
  return {b, 1.0 / t.mass_kg, t.radius_m, ball_inertia(t.mass_kg, t.radius_m)};
}

// Normal impulse magnitude for a closing speed vn < 0 between bodies of total
// inverse mass w_sum; speeds below the rest speed do not bounce.
double normal_impulse(double vn, double w_sum, double restitution, double rest_speed) {
  const double e = -vn < rest_speed ? 0.0 : restitution;
  return -(1.0 + e) * vn / w_sum;
}

// Coulomb friction impulse at a ball's contact point, for ball_spin: it
// removes as much of the sliding velocity `slide` (contact point relative to
// the other body, tangential) as the normal impulse jn allows. `w_other` is the
// other body's inverse mass at the contact. Returns the impulse on the ball.
Eigen::Vector3d friction_impulse(const BallBody& ball, const Vec3& slide, double w_other, double jn, double mu) {
  const double speed = slide.norm();
  if (speed <= 0.0) return Vec3::Zero();
  // A tangential impulse J at the contact changes the slide by J (w + r^2/I + w_other).
  const double k = ball.w + ball.radius * ball.radius / ball.inertia + w_other;
  const double j = std::min(speed / k, mu * jn);
  return (-j / speed) * slide;
}

void apply_ball_impulse(State& s, const BallBody& ball, const Vec3& n, const Vec3& impulse) {
  s.bv.col(ball.b) += ball.w * impulse;
  s.bw.col(ball.b) += ((-ball.radius * n).cross(impulse)) / ball.inertia;
}

// Rolling resistance: an angular impulse of up to `angular_impulse` (N m s)
// against the ball's rolling spin (the part of w along the surface), never
// reversing it. A net gives under a rolling ball; this is what that costs.
void roll_against(State& s, const BallBody& ball, const Vec3& n, double angular_impulse) {
  const Vec3 w = s.bw.col(ball.b);
  const Vec3 rolling = w - w.dot(n) * n;
  const double spin = rolling.norm();
  if (spin <= 0.0) return;
  const double dw = std::min(spin, angular_impulse / ball.inertia);
  s.bw.col(ball.b) -= (dw / spin) * rolling;
}

Eigen::Vector3d contact_slide(const State& s, const BallBody& ball, const Vec3& n, const Vec3& v_other) {
  const Vec3 vc = s.bv.col(ball.b) + s.bw.col(ball.b).cross(-ball.radius * n) - v_other;
  return vc - vc.dot(n) * n;
}

bool stop_if_it_can(State& s, const BallBody& ball, const Vec3& n, const Vec3& v_other, double w_other, double support,
                    double mu, double rolling_resistance, Vec3* impulse) {
  if (!(rolling_resistance > 0.0) || !(support > 0.0)) return false;
  const Vec3 rel = s.bv.col(ball.b) - v_other, w = s.bw.col(ball.b);
  // All of the spin: rolling, and drilling about the normal (a contact's
  // patch resists that too, and left alone it turns into a wander through
  // the friction of contacts whose normals lean).
  const Vec3 vt = rel - rel.dot(n) * n;
  const Vec3 j = -vt / (ball.w + w_other);
  if (j.norm() > mu * support) return false;
  if (ball.inertia * w.norm() + ball.radius * j.norm() > rolling_resistance * ball.radius * support) return false;
  s.bv.col(ball.b) += ball.w * j;
  s.bw.col(ball.b).setZero();
  *impulse = j;
  return true;
}

void NetSupport::clear() {
  entries.clear();
  total = 0.0;
  v_sum.setZero();
  moved_sum.setZero();
  n_sum.setZero();
}

void NetSupport::add(const std::int32_t* knot, const double* share, int n, double jn, const Vec3& vp, const Vec3& moved,
                     const Vec3& normal) {
  if (!(jn > 0.0)) return;
  Entry e{{0, 0, 0}, {0.0, 0.0, 0.0}, n, jn};
  for (int k = 0; k < n; ++k) {
    e.knot[static_cast<std::size_t>(k)] = knot[k];
    e.share[static_cast<std::size_t>(k)] = share[k];
  }
  entries.push_back(e);
  total += jn;
  v_sum += jn * vp;
  moved_sum += jn * moved;
  n_sum += jn * normal;
}

Vec3 stop_on_net(const Model& m, State& s, const BallBody& ball, const NetSupport& support,
                 Eigen::Matrix3Xd* reaction) {
  if (!m.has(Effect::kBallSpin) || !(support.total > 0.0) || !(support.n_sum.norm() > 0.0)) return Vec3::Zero();
  Vec3 j;
  if (!stop_if_it_can(s, ball, support.n_sum.normalized(), support.v_sum / support.total, 0.0, support.total,
                      m.ball_friction, m.net_rolling_resistance, &j))
    return Vec3::Zero();
  for (const NetSupport::Entry& e : support.entries)
    for (int k = 0; k < e.n; ++k) {
      const auto knot = e.knot[static_cast<std::size_t>(k)];
      const double dv = e.share[static_cast<std::size_t>(k)] * e.jn / support.total;  // per unit of j
      if (reaction)
        reaction->col(knot) -= (m.mass_kg[knot] * dv) * j;
      else
        s.v.col(knot) -= dv * j;
    }
  return ball.w * j;
}

}  // namespace swish
