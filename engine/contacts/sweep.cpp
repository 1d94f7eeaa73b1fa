// Continuous detection: a ball that moved far in the step is swept along
// its path against the moving net and the frame, and put back where it
// first touched.

#include <algorithm>
#include <cmath>

#include "engine/contacts/collision_pairs.hpp"
#include "engine/contacts/net_contacts.hpp"
#include "engine/geometry.hpp"

namespace swish {

namespace {

// The knots that may come within `reach` (plus their own travel) of the
// ball's path c0-c1 anywhere along it, into buf.near; returns the farthest
// any of them moved in the step.
double gather_near(const State& s, CollisionBuffers& buf, const Vec3& c0, const Vec3& c1, double reach) {
  buf.near.list.clear();
  double knot_travel = 0.0;
  for (Eigen::Index p = 0; p < s.x.cols(); ++p) {
    const double moved = (s.x.col(p) - buf.x0.col(p)).norm();
    if (segment_distance(c0, c1, s.x.col(p)) < reach + moved) {
      buf.near.list.push_back(static_cast<std::int32_t>(p));
      knot_travel = std::max(knot_travel, moved);
    }
  }
  return knot_travel;
}

}  // namespace

// The net's broad-phase reach: the longest string or cell edge.
double longest_string(const Model& m, CollisionBuffers& buf) {
  if (buf.max_string_m < 0.0) buf.max_string_m = longest_net_edge(m);
  return buf.max_string_m;
}

// Continuous detection for each ball that moved far in the step: the first
// sub-position of its path (knots interpolated alike) where it touches a
// knot, string, cell or frame capsule; the ball goes back there.
void sweep_balls(const Model& m, State& s, CollisionBuffers& buf, Profile& profile) {
  if (!buf.have_start || buf.bx0.cols() != s.bx.cols()) return;
  const bool net = m.has(Effect::kBallNet) && s.x.cols() > 0, frame = m.has(Effect::kBallFrame);
  const bool obstacles = m.has(Effect::kBallObstacle) && !m.obstacles.empty();
  if (!net && !frame && !obstacles) return;
  const double longest = net ? longest_string(m, buf) : 0.0;
  const auto& strings = m.springs[static_cast<int>(SpringKind::kStructural)];
  std::vector<std::int32_t>& near = buf.near.list;
  buf.near.flag.assign(static_cast<std::size_t>(s.x.cols()), 0);
  std::int64_t tests = 0;
  for (Eigen::Index b = 0; b < s.bx.cols(); ++b) {
    const BallBody ball = ball_body(m, b);
    const Vec3 c0 = buf.bx0.col(b), c1 = s.bx.col(b);
    const double travel = (c1 - c0).norm();
    const double sub = 0.5 * ball.radius;
    if (travel <= sub) continue;  // the end-of-step tests cannot miss what it crossed
    // Knots that may come within reach anywhere along the path.
    const double knot_travel = net ? gather_near(s, buf, c0, c1, ball.radius + m.epsilon_m + 2.0 * longest) : 0.0;
    if (!net) near.clear();
    tests += s.x.cols();
    if (near.empty() && (!frame || m.capsules.empty()) && !obstacles) continue;
    const int steps = static_cast<int>(std::ceil((travel + knot_travel) / sub));
    std::vector<std::uint8_t>& is_near = buf.near.flag;
    for (std::int32_t p : near) is_near[static_cast<std::size_t>(p)] = 1;
    auto at = [&](std::int32_t p, double t) -> Vec3 { return buf.x0.col(p) + t * (s.x.col(p) - buf.x0.col(p)); };
    auto vel = [&](std::int32_t p) -> Vec3 { return (s.x.col(p) - buf.x0.col(p)) / m.dt_s; };
    const Vec3 vb = s.bv.col(b);
    // A touch counts when the ball is within its radius of the point and
    // closing on it: a ball already resting or rolling on the net is not
    // stopped, one arriving at it is.
    auto closing = [&](const Vec3& c, const Vec3& p, const Vec3& vp, double reach) {
      const Vec3 d = c - p;
      const double dist = d.norm();
      return dist < reach && dist > 0.0 && (vb - vp).dot(d) < 0.0;
    };
    for (int k = 1; k <= steps; ++k) {
      const double t = static_cast<double>(k) / steps;
      const Vec3 c = c0 + t * (c1 - c0);
      bool touch = false;
      for (const Capsule& cap : m.capsules)
        if (frame && !touch)
          touch = closing(c, cap.a + closest_on_segment(cap.a, cap.b, c) * (cap.b - cap.a), Vec3::Zero(),
                          ball.radius + cap.radius_m);
      for (std::size_t o = 0; obstacles && !touch && o < m.obstacles.size(); ++o) {
        SurfacePoint sp;
        touch = nearest_surface(m.obstacles[o], c, ball.radius, &sp) && vb.dot(sp.normal) < 0.0;
      }
      for (std::size_t q = 0; !touch && q < near.size(); ++q)
        touch = closing(c, at(near[q], t), vel(near[q]), ball.radius);
      for (std::size_t q = 0; net && !touch && q < strings.size(); ++q) {
        const std::int32_t i = strings.i[q], j = strings.j[q];
        if (!is_near[static_cast<std::size_t>(i)] && !is_near[static_cast<std::size_t>(j)]) continue;
        ++tests;
        const Vec3 a = at(i, t), e = at(j, t);
        const double u = closest_on_segment(a, e, c);
        touch = closing(c, a + u * (e - a), (1.0 - u) * vel(i) + u * vel(j), ball.radius);
      }
      for (std::size_t q = 0; net && !touch && q < m.cells.size(); ++q) {
        const auto& tri = m.cells[q];
        if (!is_near[static_cast<std::size_t>(tri[0])] && !is_near[static_cast<std::size_t>(tri[1])] &&
            !is_near[static_cast<std::size_t>(tri[2])])
          continue;
        ++tests;
        const Vec3 a = at(tri[0], t), bb = at(tri[1], t), cc = at(tri[2], t);
        const Vec3 w = closest_on_triangle(a, bb, cc, c);
        touch = closing(c, w[0] * a + w[1] * bb + w[2] * cc,
                        w[0] * vel(tri[0]) + w[1] * vel(tri[1]) + w[2] * vel(tri[2]), ball.radius);
      }
      if (!touch) continue;
      if (k < steps) {
        // Back to where it first touched; the tests below answer it there.
        profile.projected_j += lift_energy(m, 1.0 / ball.w, c - c1);
        s.bx.col(b) = c;
        ++profile.contacts;
      }
      break;
    }
    for (std::int32_t p : near) is_near[static_cast<std::size_t>(p)] = 0;
  }
  profile.count(Effect::kBallNet, tests);
}

}  // namespace swish
