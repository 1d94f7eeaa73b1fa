// Balls against the net at the step's end: each knot, string and cell
// within reach answered as one contact point of weighted knots.

#include <algorithm>
#include <cmath>

#include "engine/contacts/collision_pairs.hpp"
#include "engine/contacts/contact_response.hpp"
#include "engine/contacts/net_contacts.hpp"
#include "engine/geometry.hpp"
#include "engine/integrators/integrators.hpp"

namespace swish {

namespace {

// Fraction of a ball's sinking into the net undone per step.
constexpr double kSinkRecovery = 0.2;
// How far past the tolerance band a slowly closing pair is looked at, in
// radii (it is a contact only if it would reach the band within the step).
constexpr double kSpeculativeReach = 0.05;
// A resting contact's approach over the step is undone up to this share of
// the tolerance band.
constexpr double kUndoLimit = 0.1;
// The most closing speed, in rest speeds, that one step's forces may make
// of a resting contact (ten: 0.5 m/s at the default rest speed).
constexpr double kForcedRest = 10.0;

// Where a contact's pair was when the step began: the net point's move over
// the step (same weights), and the pair's normal speed then. Without a
// remembered start (no ball could meet the net then), as if nothing moved.
struct PairStart {
  Vec3 point_moved = Vec3::Zero();
  Vec3 ball_moved = Vec3::Zero();
  double vn = 0.0;
  bool known = false;
};

PairStart pair_start(const State& s, const CollisionBuffers& buf, Eigen::Index ball, const std::int32_t* idx,
                     const double* b, int n, const Vec3& nrm) {
  PairStart start;
  if (!buf.have_start || buf.bx0.cols() != s.bx.cols() || buf.x0.cols() != s.x.cols()) return start;
  Vec3 vp0 = Vec3::Zero();
  for (int k = 0; k < n; ++k) {
    start.point_moved += b[k] * (s.x.col(idx[k]) - buf.x0.col(idx[k]));
    vp0 += b[k] * buf.v0.col(idx[k]);
  }
  start.ball_moved = s.bx.col(ball) - buf.bx0.col(ball);
  start.vn = (buf.bv0.col(ball) - vp0).dot(nrm);
  start.known = true;
  return start;
}

// How far the pair closed along the normal over the step.
double approach_over_step(const PairStart& start, const Vec3& nrm) {
  return start.known ? -(start.ball_moved - start.point_moved).dot(nrm) : 0.0;
}

// A resting contact holds the pair where its end velocities keep it: the
// integrator moved the ball and the knots by velocities the contact had not
// yet answered (a symplectic step by the step's fall, h^2 g (1 + M/m) into
// the knots; an explicit one by the start's), so their approach along the
// normal over the step is undone, shared by inverse mass as the impulse is.
// Left alone, the push-out below held the ball against that sinking and its
// velocity stayed at the approach's: 15 mm/s on the basket, the ball still.
// Returns how far the pair came apart.
double undo_approach(const Model& m, State& s, const BallBody& ball, const std::int32_t* idx, const double* wk, int n,
                     const Vec3& nrm, double w_sum, double approach, Profile& profile) {
  if (!(approach > 0.0)) return 0.0;
  const Vec3 lift = (ball.w / w_sum * approach) * nrm;
  profile.projected_j += lift_energy(m, 1.0 / ball.w, lift);
  s.bx.col(ball.b) += lift;
  for (int k = 0; k < n; ++k) {
    if (!(wk[k] > 0.0)) continue;
    const Vec3 drop = -(wk[k] / w_sum * approach) * nrm;
    profile.projected_j += lift_energy(m, 1.0 / m.inv_mass[idx[k]], drop);
    s.x.col(idx[k]) += drop;
  }
  return approach;
}

// One contact of a ball with the net point p = sum_k b_k x_k over n = 1 (a
// knot), 2 (a string) or 3 (a cell) particles with weights b_k, the record's,
// p where the knots are now. The impulse on p goes to the particles by their
// weights, so p's inverse mass is sum_k b_k^2 w_k; a pinned particle (w = 0)
// takes none.
void ball_net_contact(const Model& m, State& s, const BallBody& ball, const ContactRecord& r, CollisionBuffers& buf,
                      Profile& profile) {
  const std::int32_t* idx = r.knot.data();
  const double* b = r.w.data();
  const int n = r.n;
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
  if (dist >= ball.radius + m.epsilon_m + kSpeculativeReach * ball.radius || dist <= 0.0) return;
  const Vec3 nrm = d / dist;
  const double w_sum = ball.w + w_point;
  const double vn = (s.bv.col(ball.b) - vp).dot(nrm);
  const bool closing = vn < 0.0;
  const PairStart start = pair_start(s, buf, ball.b, idx, b, n, nrm);
  // It bounces if it closes faster than the rest speed, unless it did not
  // when the step began and closes now by less than kForcedRest rest
  // speeds: a closing speed the step's own forces made is resting (a heavy
  // ball's weight on light knots, h g (1 + M/m) a step: 0.16 m/s for 3 kg on
  // 0.2 kg knots at 1 ms), a net snapping into a ball is not.
  const bool bounces = closing && -vn >= m.rest_speed_m_s &&
                       (!start.known || -start.vn >= m.rest_speed_m_s || -vn >= kForcedRest * m.rest_speed_m_s);
  // Outside the tolerance band: a contact only if it is resting and closes
  // fast enough to pass the band's edge within the next step, and then only
  // that much of the closing is taken out. A ball at rest lies at that edge;
  // without this the contact flickered on and off there (the light knots
  // beneath, pushed up by their springs, close h (F/m + g) a step), and
  // each time it came back it bounced.
  const double gap = dist - (ball.radius + m.epsilon_m);
  if (gap >= 0.0 && !(closing && !bounces && gap + m.dt_s * vn < 0.0)) return;
  double depth = ball.radius - dist;
  // A resting contact inside the band: its approach over the step undone
  // (undo_approach), while that approach is a small part of the band (a
  // tenth: what a step's fall makes at rest, not what an implicit solve left
  // when its iterations stopped short, which moved the peer net's knots by
  // millimetres and put energy in). Not where the knots were just placed:
  // by the strain limiter (moving them again stretched strings past its
  // limit) or by local-global's holds, which keep the ball on the net in
  // positions within its solve.
  const bool placed = m.has(Effect::kStrainLimit) || integrator_info(m.integrator).kind == IntegratorKind::kLocalGlobal;
  const double approach = approach_over_step(start, nrm);
  if (closing && !bounces && gap < 0.0 && !placed && approach < kUndoLimit * m.epsilon_m)
    depth -= undo_approach(m, s, ball, idx, wk, n, nrm, w_sum, approach, profile);
  // What has sunk in is undone by moving the ball out by a fraction of the
  // depth per step (a split impulse): moving the knots out would stretch the
  // net for nothing, and a separating velocity made a resting ball jitter and,
  // along leaning normals, drift.
  if (depth > 0.0) {
    const Vec3 push = kSinkRecovery * depth * nrm;
    profile.projected_j += lift_energy(m, 1.0 / ball.w, push);
    s.bx.col(ball.b) += push;
  }
  if (closing) {
    const double target = bounces ? -m.ball_restitution * vn : (gap > 0.0 ? -gap / m.dt_s : 0.0);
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
    buf.support.add(idx, wk, n, jn, vp, start.point_moved, nrm);
    ++profile.contacts;
  }
}

}  // namespace

void ball_net(const Model& m, State& s, CollisionBuffers& buf, Profile& profile) {
  longest_string(m, buf);
  const Eigen::Index np = s.x.cols();
  std::int64_t tests = 0;
  buf.clearance.assign(static_cast<std::size_t>(s.bx.cols()), -1.0);
  // Impulses applied one after another favour whichever comes first, so the
  // order flips every step; otherwise a ball on a symmetric net drifts
  // towards the higher indices.
  const bool reverse = (s.steps & 1) != 0;
  for (Eigen::Index b = 0; b < s.bx.cols(); ++b) {
    const BallBody ball = ball_body(m, b);
    // Broad phase: knots within reach of the ball, allowing for stretched strings.
    const double reach = ball.radius + m.epsilon_m + 2.0 * buf.max_string_m;
    // Each contact answered as it is found, knots, then strings, then cells:
    // a hit has already turned the ball, so the approaching test keeps a
    // knot's strings and cells from answering twice.
    buf.support.clear();
    const NetSearch found = visit_net_features(m, s, b, reach, reverse, buf.near, [&](const ContactRecord& r) {
      ball_net_contact(m, s, ball, r, buf, profile);
    });
    tests += np + found.tested;
    // How far the centre is from the nearest cell (the cells of far knots count as far).
    const double far = reach - buf.max_string_m;
    if (found.near == 0) {
      buf.clearance[static_cast<std::size_t>(b)] = far;
      continue;
    }
    // Held where it lies: the step moved it along the net before the
    // contacts answered (on a sloping net, gravity's share along the slope),
    // and a ball held by friction must not creep by that every step, so its
    // slide over the step relative to its support is undone.
    if (stop_on_net(m, s, ball, buf.support).squaredNorm() > 0.0 && buf.have_start) {
      const Vec3 n = buf.support.n_sum.normalized();
      const Vec3 slid = (s.bx.col(b) - buf.bx0.col(b)) - buf.support.moved_sum / buf.support.total;
      const Vec3 back = -(slid - slid.dot(n) * n);
      profile.projected_j += lift_energy(m, 1.0 / ball.w, back);
      s.bx.col(b) += back;
    }
    buf.clearance[static_cast<std::size_t>(b)] = std::sqrt(std::min(far * far, found.nearest_cell2));
    tests += static_cast<std::int64_t>(found.near);
  }
  profile.count(Effect::kBallNet, tests);
}

}  // namespace swish
