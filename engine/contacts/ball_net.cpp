// Balls against the net at the step's end: each knot, string and cell
// within reach answered as one contact point of weighted knots.

#include <algorithm>
#include <cmath>

#include "engine/contacts/collision_pairs.hpp"
#include "engine/contacts/contact_response.hpp"
#include "engine/geometry.hpp"

namespace swish {

namespace {

// Fraction of a ball's sinking into the net undone per step.
constexpr double kSinkRecovery = 0.2;

// One contact of a ball with the net point p = sum_k b_k x_k over n = 1 (a
// knot), 2 (a string) or 3 (a cell) particles with weights b_k. The impulse on
// p goes to the particles by their weights, so p's inverse mass is
// sum_k b_k^2 w_k; a pinned particle (w = 0) takes none.
void ball_net_contact(const Model& m, State& s, const BallBody& ball, const std::int32_t* idx, const double* b, int n,
                      NetSupport& support, Profile& profile) {
  Vec3 p = Vec3::Zero(), vp = Vec3::Zero();
  double wk[3], w_point = 0.0;
  for (int k = 0; k < n; ++k) {
    p += b[k] * s.x.col(idx[k]);
    vp += b[k] * s.v.col(idx[k]);
    wk[k] = b[k] * m.inv_mass[idx[k]];
    w_point += b[k] * wk[k];
  }
  const Vec3 d = s.bx.col(ball.b) - p;
  const double dist = d.norm();
  if (dist >= ball.radius + m.epsilon_m || dist <= 0.0) return;
  const Vec3 nrm = d / dist;
  const double w_sum = ball.w + w_point;
  const double vn = (s.bv.col(ball.b) - vp).dot(nrm);
  // What has sunk in is undone by moving the ball out by a fraction of the
  // depth per step (a split impulse): moving the knots out would stretch the
  // net for nothing, and a separating velocity made a resting ball jitter and,
  // along leaning normals, drift.
  const double depth = ball.radius - dist;
  if (depth > 0.0) {
    const Vec3 push = kSinkRecovery * depth * nrm;
    profile.projected_j += lift_energy(m, 1.0 / ball.w, push);
    s.bx.col(ball.b) += push;
  }
  if (vn < 0.0) {
    const double target = -vn >= m.rest_speed_m_s ? -m.ball_restitution * vn : 0.0;
    const double jn = (target - vn) / w_sum;
    Vec3 impulse = jn * nrm;
    Vec3 stop;
    if (m.has(Effect::kBallSpin)) {
      if (stop_if_it_can(s, ball, nrm, vp, w_point, jn, m.ball_friction, m.net_rolling_resistance, &stop)) {
        for (int k = 0; k < n; ++k) s.v.col(idx[k]) -= wk[k] * stop;
      } else {
        impulse += friction_impulse(ball, contact_slide(s, ball, nrm, vp), w_point, jn, m.ball_friction);
        roll_against(s, ball, nrm, m.net_rolling_resistance * ball.radius * jn);
      }
    }
    apply_ball_impulse(s, ball, nrm, impulse);
    for (int k = 0; k < n; ++k) s.v.col(idx[k]) -= wk[k] * impulse;
    support.add(idx, wk, n, jn, vp, nrm);
    ++profile.contacts;
  }
}

}  // namespace

void ball_net(const Model& m, State& s, CollisionBuffers& buf, Profile& profile) {
  const auto& strings = m.springs[static_cast<int>(SpringKind::kStructural)];
  longest_string(m, buf);
  const Eigen::Index np = s.x.cols();
  buf.is_near.assign(static_cast<std::size_t>(np), 0);
  auto near = [&](std::int32_t p) { return buf.is_near[static_cast<std::size_t>(p)] != 0; };
  std::int64_t tests = 0;
  buf.clearance.assign(static_cast<std::size_t>(s.bx.cols()), -1.0);
  for (Eigen::Index b = 0; b < s.bx.cols(); ++b) {
    const BallBody ball = ball_body(m, b);
    // Broad phase: knots within reach of the ball, allowing for stretched strings.
    const double reach = ball.radius + m.epsilon_m + 2.0 * buf.max_string_m;
    buf.near.clear();
    const Vec3 c = s.bx.col(b);
    for (Eigen::Index p = 0; p < np; ++p)
      if ((s.x.col(p) - c).squaredNorm() < reach * reach) {
        buf.near.push_back(static_cast<std::int32_t>(p));
        buf.is_near[static_cast<std::size_t>(p)] = 1;
      }
    tests += np;
    // How far the centre is from the nearest cell (the cells of far knots count as far).
    const double far = reach - buf.max_string_m;
    double clearance2 = far * far;
    if (buf.near.empty()) {
      buf.clearance[static_cast<std::size_t>(b)] = far;
      continue;
    }
    buf.support.clear();
    // Knots, then strings, then cells: a hit has already turned the ball, so
    // the approaching test keeps a knot's strings and cells from answering
    // twice. Impulses applied one after another favour whichever comes first,
    // so the order flips every step; otherwise a ball on a symmetric net
    // drifts towards the higher indices.
    const bool reverse = (s.steps & 1) != 0;
    auto order = [reverse](std::size_t q, std::size_t n) { return reverse ? n - 1 - q : q; };
    const double one = 1.0;
    const std::size_t nk = buf.near.size(), ns = strings.size(), nc = m.cells.size();
    for (std::size_t q = 0; q < nk; ++q)
      ball_net_contact(m, s, ball, &buf.near[order(q, nk)], &one, 1, buf.support, profile);
    for (std::size_t q = 0; q < ns; ++q) {
      const std::size_t k = order(q, ns);
      const std::int32_t ij[2] = {strings.i[k], strings.j[k]};
      if (!near(ij[0]) && !near(ij[1])) continue;
      ++tests;
      const double t = closest_on_segment(s.x.col(ij[0]), s.x.col(ij[1]), c);
      const double w[2] = {1.0 - t, t};
      if (t > 0.0 && t < 1.0) ball_net_contact(m, s, ball, ij, w, 2, buf.support, profile);
    }
    for (std::size_t q = 0; q < nc; ++q) {
      const auto& tri = m.cells[order(q, nc)];
      if (!near(tri[0]) && !near(tri[1]) && !near(tri[2])) continue;
      ++tests;
      const Vec3 w = closest_on_triangle(s.x.col(tri[0]), s.x.col(tri[1]), s.x.col(tri[2]), s.bx.col(b));
      clearance2 = std::min(
          clearance2, (w[0] * s.x.col(tri[0]) + w[1] * s.x.col(tri[1]) + w[2] * s.x.col(tri[2]) - c).squaredNorm());
      // A corner is a knot, answered above; edges and the diagonal are not
      // all strings, so they count here (a string hit there already separated).
      if (w.maxCoeff() < 1.0) ball_net_contact(m, s, ball, tri.data(), w.data(), 3, buf.support, profile);
    }
    // Held where it lies: the step moved it before the contacts answered, by
    // dt times the slide they have now taken out (on a sloping net, gravity's
    // share along the slope), and a ball held by friction must not creep by
    // that every step.
    const Vec3 held = stop_on_net(m, s, ball, buf.support);
    if (held.squaredNorm() > 0.0) {
      profile.projected_j += lift_energy(m, 1.0 / ball.w, m.dt_s * held);
      s.bx.col(b) += m.dt_s * held;
    }
    buf.clearance[static_cast<std::size_t>(b)] = std::sqrt(clearance2);
    for (std::int32_t p : buf.near) buf.is_near[static_cast<std::size_t>(p)] = 0;
    tests += static_cast<std::int64_t>(buf.near.size());
  }
  profile.count(Effect::kBallNet, tests);
}

}  // namespace swish
