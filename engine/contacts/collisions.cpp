#include "engine/contacts/collisions.hpp"

#include <algorithm>
#include <cmath>

#include "engine/contacts/contact_response.hpp"
#include "engine/contacts/net_contacts.hpp"
#include "engine/contacts/net_passage.hpp"
#include "engine/effects/effect.hpp"
#include "engine/energy.hpp"
#include "engine/geometry.hpp"

namespace swish {

namespace {

// Fraction of a ball's sinking into the net undone per step.
constexpr double kSinkRecovery = 0.2;

// Gravitational energy a body of `mass` gains when moved by `move`, J.
double lift_energy(const Model& m, double mass, const Vec3& move) {
  return m.has(Effect::kGravity) ? -mass * m.gravity_m_s2.dot(move) : 0.0;
}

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

double longest_string(const Model& m, CollisionBuffers& buf);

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

// The net's broad-phase reach: the longest string or cell edge.
double longest_string(const Model& m, CollisionBuffers& buf) {
  if (buf.max_string_m < 0.0) buf.max_string_m = longest_net_edge(m);
  return buf.max_string_m;
}

// The knots that may come within `reach` (plus their own travel) of the
// ball's path c0-c1 anywhere along it, into buf.near; returns the farthest
// any of them moved in the step.
double gather_near(const State& s, CollisionBuffers& buf, const Vec3& c0, const Vec3& c1, double reach) {
  buf.near.clear();
  double knot_travel = 0.0;
  for (Eigen::Index p = 0; p < s.x.cols(); ++p) {
    const double moved = (s.x.col(p) - buf.x0.col(p)).norm();
    if (segment_distance(c0, c1, s.x.col(p)) < reach + moved) {
      buf.near.push_back(static_cast<std::int32_t>(p));
      knot_travel = std::max(knot_travel, moved);
    }
  }
  return knot_travel;
}

// Continuous detection for each ball that moved far in the step: the first
// sub-position of its path (knots interpolated alike) where it touches a
// knot, string, cell or frame capsule; the ball goes back there.
void sweep_balls(const Model& m, State& s, CollisionBuffers& buf, Profile& profile) {
  if (!buf.have_start || buf.bx0.cols() != s.bx.cols()) return;
  const bool net = m.has(Effect::kBallNet) && s.x.cols() > 0, frame = m.has(Effect::kBallFrame);
  if (!net && !frame) return;
  const double longest = net ? longest_string(m, buf) : 0.0;
  const auto& strings = m.springs[static_cast<int>(SpringKind::kStructural)];
  std::vector<std::int32_t>& near = buf.near;
  buf.is_near.assign(static_cast<std::size_t>(s.x.cols()), 0);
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
    if (near.empty() && (!frame || m.capsules.empty())) continue;
    const int steps = static_cast<int>(std::ceil((travel + knot_travel) / sub));
    std::vector<std::uint8_t>& is_near = buf.is_near;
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

// Where a ball's centre first crossed a cell in the step: at u of the way
// (2 when it crossed none), from the side `side` of the cell's normal, at
// the cell's barycentric weights.
struct Crossing {
  double u = 2.0, side = 0.0;
  Vec3 weights = Vec3::Zero();
  std::size_t cell = 0;
};

// The first crossing of the centre's path c0-c1 among the cells whose three
// knots are marked in buf.is_near.
Crossing first_crossing(const Model& m, const State& s, const CollisionBuffers& buf, const Vec3& c0, const Vec3& c1) {
  const std::vector<std::uint8_t>& near = buf.is_near;
  Crossing x;
  for (std::size_t q = 0; q < m.cells.size(); ++q) {
    const auto& t = m.cells[q];
    if (!near[static_cast<std::size_t>(t[0])] || !near[static_cast<std::size_t>(t[1])] ||
        !near[static_cast<std::size_t>(t[2])])
      continue;
    double u, sd;
    Vec3 w;
    if (centre_crossing(buf.x0.col(t[0]), buf.x0.col(t[1]), buf.x0.col(t[2]), s.x.col(t[0]), s.x.col(t[1]),
                        s.x.col(t[2]), c0, c1, &u, &sd, &w) &&
        u < x.u) {
      x.u = u;
      x.side = sd;
      x.weights = w;
      x.cell = q;
    }
  }
  return x;
}

// The last line of defence: a ball whose centre crossed one of the net's
// cells in the step (contact failed to hold it: a step too large for the
// net's motion, a pocket folding round the ball) is put back a radius off the
// cell, on the side it came from, and its approach there taken out by a
// momentum-conserving impulse with the cell's knots. Its lift counts as
// energy put in; the rescue is counted in the profile.
void keep_sides(const Model& m, State& s, CollisionBuffers& buf, Profile& profile) {
  if (!buf.have_start || !m.has(Effect::kBallNet) || m.cells.empty() || buf.bx0.cols() != s.bx.cols()) return;
  // A ball that moved less than half its radius (so the sweep did not move
  // it) and ends farther from every cell than it and the knots moved cannot
  // have crossed one (ball_net measured the clearance): the common case, a
  // ball resting on the net or flying far from it, costs nothing more.
  double knot_travel2 = 0.0;
  for (Eigen::Index p = 0; p < s.x.cols(); ++p)
    knot_travel2 = std::max(knot_travel2, (s.x.col(p) - buf.x0.col(p)).squaredNorm());
  const double knot_travel = std::sqrt(knot_travel2);
  double edge = -1.0;
  for (Eigen::Index b = 0; b < s.bx.cols(); ++b) {
    const BallBody ball = ball_body(m, b);
    const Vec3 c0 = buf.bx0.col(b);
    const double travel = (s.bx.col(b) - c0).norm();
    const double clearance =
        b < static_cast<Eigen::Index>(buf.clearance.size()) ? buf.clearance[static_cast<std::size_t>(b)] : -1.0;
    if (travel < 0.5 * ball.radius && clearance > travel + knot_travel) continue;
    // Broad phase: a centre inside a cell at some time of the step is within
    // the cell's longest edge of each corner then, so at the step's end within
    // that edge plus the ball's and the knots' travel of all three corners.
    if (edge < 0.0) {
      double edge2 = 0.0;
      for (const auto& t : m.cells)
        for (int k = 0; k < 3; ++k) edge2 = std::max(edge2, (s.x.col(t[k]) - s.x.col(t[(k + 1) % 3])).squaredNorm());
      edge = std::sqrt(edge2);
      profile.count(Effect::kBallNet, static_cast<std::int64_t>(m.cells.size()));
      buf.is_near.assign(static_cast<std::size_t>(s.x.cols()), 0);
    }
    std::vector<std::uint8_t>& near = buf.is_near;
    const double reach = edge + knot_travel + travel;
    bool any = false;
    for (Eigen::Index p = 0; p < s.x.cols(); ++p) {
      const bool in = (s.x.col(p) - s.bx.col(b)).squaredNorm() <= reach * reach;
      near[static_cast<std::size_t>(p)] = in ? 1 : 0;
      any = any || in;
    }
    profile.count(Effect::kBallNet, s.x.cols());
    if (!any) continue;
    // Put back, then looked at again: in a pocket narrower than the ball the
    // way back can cross another cell, so from the second round it goes
    // only just off the cell it crossed (the contacts then push it out).
    for (int round = 0; round < 8; ++round) {
      const Vec3 c1 = s.bx.col(b);
      const Crossing x = first_crossing(m, s, buf, c0, c1);
      if (x.u > 1.0) break;
      const double side = x.side;
      const Vec3& weights = x.weights;
      const auto& t = m.cells[x.cell];
      const Vec3 a = s.x.col(t[0]), bb = s.x.col(t[1]), e = s.x.col(t[2]);
      const Vec3 area = (bb - a).cross(e - a);
      const double len = area.norm();
      if (!(len > 0.0)) break;
      const Vec3 n = side * area / len;
      const Vec3 p = weights[0] * a + weights[1] * bb + weights[2] * e;
      const Vec3 to = p + (round == 0 ? ball.radius : 1e-3 * ball.radius) * n;
      profile.projected_j += lift_energy(m, 1.0 / ball.w, to - c1);
      s.bx.col(b) = to;
      Vec3 vp = Vec3::Zero();
      double w_point = 0.0, wk[3];
      for (int k = 0; k < 3; ++k) {
        vp += weights[k] * s.v.col(t[k]);
        wk[k] = weights[k] * m.inv_mass[t[k]];
        w_point += weights[k] * wk[k];
      }
      const double vn = (s.bv.col(b) - vp).dot(n);
      if (vn < 0.0) {
        const double j = -vn / (ball.w + w_point);
        s.bv.col(b) += ball.w * j * n;
        for (int k = 0; k < 3; ++k) s.v.col(t[k]) -= wk[k] * j * n;
      }
      ++profile.rescues;
    }
  }
}

}  // namespace

void CollisionBuffers::remember(const Model& m, const State& s) {
  // The sweep and the side check need where the step began: copied when a
  // ball can meet the net or the frame.
  have_start = s.bx.cols() > 0 && (m.has(Effect::kBallNet) || m.has(Effect::kBallFrame));
  if (!have_start) return;
  x0 = s.x;
  bx0 = s.bx;
}

void respond_to_collisions(const Model& m, State& s, CollisionBuffers& buf, Profile& profile) {
  if (m.has(Effect::kNetGround)) net_ground(m, s, profile);
  const bool balls = s.bx.cols() > 0;
  if (!balls) return;
  sweep_balls(m, s, buf, profile);
  if (m.has(Effect::kBallGround)) ball_ground(m, s, profile);
  if (m.has(Effect::kBallBall)) ball_ball(m, s, profile);
  if (m.has(Effect::kBallFrame)) ball_frame(m, s, profile);
  if (m.has(Effect::kBallNet)) {
    ball_net(m, s, buf, profile);
    keep_sides(m, s, buf, profile);
  }
}

}  // namespace swish
