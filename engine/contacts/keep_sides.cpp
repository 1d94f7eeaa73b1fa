// The last line of defence against a ball passing the net: a centre that
// crossed a cell in the step goes back to the side it came from.

#include <algorithm>
#include <cmath>

#include "engine/contacts/collision_pairs.hpp"
#include "engine/contacts/contact_response.hpp"
#include "engine/contacts/net_passage.hpp"

namespace swish {

namespace {

// Where a ball's centre first crossed a cell in the step: at u of the way
// (2 when it crossed none), from the side `side` of the cell's normal, at
// the cell's barycentric weights.
struct Crossing {
  double u = 2.0, side = 0.0;
  Vec3 weights = Vec3::Zero();
  std::size_t cell = 0;
};

// The first crossing of the centre's path c0-c1 among the cells whose three
// knots are marked in buf.near.flag.
Crossing first_crossing(const Model& m, const State& s, const CollisionBuffers& buf, const Vec3& c0, const Vec3& c1) {
  const std::vector<std::uint8_t>& near = buf.near.flag;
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

}  // namespace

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
      buf.near.flag.assign(static_cast<std::size_t>(s.x.cols()), 0);
    }
    std::vector<std::uint8_t>& near = buf.near.flag;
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

}  // namespace swish
