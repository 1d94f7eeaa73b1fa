#include "engine/contacts/net_contacts.hpp"

#include <algorithm>
#include <cmath>

#include "engine/geometry.hpp"

namespace swish {

double longest_net_edge(const Model& m) {
  double longest = 0.0;
  for (double l : m.springs[static_cast<int>(SpringKind::kStructural)].rest_m) longest = std::max(longest, l);
  for (const auto& c : m.cells)
    for (int k = 0; k < 3; ++k)
      longest = std::max(longest, (m.rest_position_m.col(c[k]) - m.rest_position_m.col(c[(k + 1) % 3])).norm());
  return longest;
}

bool make_record(const Model& m, const State& s, Eigen::Index b, const Vec3& c, const std::int32_t* idx,
                 const double* w, int n, ContactRecord& r) {
  Vec3 p = Vec3::Zero(), vp = Vec3::Zero();
  for (int k = 0; k < n; ++k) {
    p += w[k] * s.x.col(idx[k]);
    vp += w[k] * s.v.col(idx[k]);
  }
  const Vec3 d = c - p;
  const double dist = d.norm();
  if (!(dist > 0.0)) return false;
  r.ball = static_cast<std::int32_t>(b);
  r.n = n;
  for (int k = 0; k < n; ++k) {
    r.knot[static_cast<std::size_t>(k)] = idx[k];
    r.w[static_cast<std::size_t>(k)] = w[k];
  }
  r.point = p;
  r.normal = d / dist;
  r.gap_m = dist - m.throws[static_cast<std::size_t>(b)].radius_m;
  r.approach_m_s = -(s.bv.col(b) - vp).dot(r.normal);
  r.active = false;
  return true;
}

NetSearch ball_net_records(const Model& m, const State& s, Eigen::Index b, double reach, NearKnots& near,
                           std::vector<ContactRecord>& out) {
  return visit_net_features(m, s, b, reach, false, near, [&out](const ContactRecord& r) { out.push_back(r); });
}

void find_net_contacts(const Model& m, const State& s, const Eigen::Matrix3Xd& v_pred, const Eigen::Matrix3Xd& bv_pred,
                       double h, double longest, std::vector<ContactRecord>& out) {
  out.clear();
  const Eigen::Index np = s.x.cols();
  if (!m.has(Effect::kBallNet) || np == 0) return;
  const double fall = m.has(Effect::kGravity) ? h * h * m.gravity_m_s2.norm() : 0.0;
  double fastest_knot = 0.0;
  for (Eigen::Index p = 0; p < np; ++p)
    if (m.inv_mass[p] != 0.0)
      fastest_knot = std::max({fastest_knot, s.v.col(p).squaredNorm(), v_pred.col(p).squaredNorm()});
  fastest_knot = std::sqrt(fastest_knot);
  NearKnots near;
  std::vector<ContactRecord> found;
  for (Eigen::Index b = 0; b < s.bx.cols(); ++b) {
    const double radius = m.throws[static_cast<std::size_t>(b)].radius_m;
    const Vec3 vb = s.bv.col(b), vb_pred = bv_pred.col(b);
    const double slack = m.epsilon_m + h * (std::max(vb.norm(), vb_pred.norm()) + fastest_knot) + fall;
    found.clear();
    ball_net_records(m, s, b, radius + slack + 2.0 * longest, near, found);
    // Kept when the ball is within reach of the point, now or by the step's
    // end at the predicted speeds.
    for (ContactRecord& r : found) {
      Vec3 vp_pred = Vec3::Zero();
      for (int k = 0; k < r.n; ++k)
        vp_pred += r.w[static_cast<std::size_t>(k)] * v_pred.col(r.knot[static_cast<std::size_t>(k)]);
      const double closing = std::max({0.0, r.approach_m_s, -(vb_pred - vp_pred).dot(r.normal)});
      if (r.gap_m >= m.epsilon_m + h * closing + fall) continue;
      // On from the start: touching (sunk in, its row holds it from sinking
      // deeper), or closing its gap within the step at the start's speed
      // (its row lets it close no more than the gap). A contact in the
      // tolerance band that closes slower is not: its row's target, the
      // gap closed within the step, would pull the ball and the net together
      // at gap / h, faster the shorter the step (the disc trampoline was
      // thrown up at 46 m/s at 2.48 s, each halving of the step doubling the
      // pull); the active set takes it in if the step's velocities would
      // close it past touching.
      r.active = r.gap_m <= 0.0 || r.gap_m < h * r.approach_m_s;
      out.push_back(r);
    }
  }
}

}  // namespace swish
