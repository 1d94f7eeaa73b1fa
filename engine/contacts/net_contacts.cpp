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

void find_net_contacts(const Model& m, const State& s, const Eigen::Matrix3Xd& v_pred, const Eigen::Matrix3Xd& bv_pred,
                       double h, double longest, std::vector<NetContact>& out) {
  out.clear();
  const Eigen::Index np = s.x.cols();
  if (!m.has(Effect::kBallNet) || np == 0) return;
  const double fall = m.has(Effect::kGravity) ? h * h * m.gravity_m_s2.norm() : 0.0;
  double fastest_knot = 0.0;
  for (Eigen::Index p = 0; p < np; ++p)
    if (m.inv_mass[p] != 0.0)
      fastest_knot = std::max({fastest_knot, s.v.col(p).squaredNorm(), v_pred.col(p).squaredNorm()});
  fastest_knot = std::sqrt(fastest_knot);
  const auto& strings = m.springs[static_cast<int>(SpringKind::kStructural)];
  std::vector<std::uint8_t> near(static_cast<std::size_t>(np), 0);
  std::vector<std::int32_t> near_list;
  for (Eigen::Index b = 0; b < s.bx.cols(); ++b) {
    const double radius = m.throws[static_cast<std::size_t>(b)].radius_m;
    const Vec3 c = s.bx.col(b), vb = s.bv.col(b), vb_pred = bv_pred.col(b);
    const double slack = m.epsilon_m + h * (std::max(vb.norm(), vb_pred.norm()) + fastest_knot) + fall;
    const double reach = radius + slack + 2.0 * longest;
    near_list.clear();
    for (Eigen::Index p = 0; p < np; ++p)
      if ((s.x.col(p) - c).squaredNorm() < reach * reach) {
        near[static_cast<std::size_t>(p)] = 1;
        near_list.push_back(static_cast<std::int32_t>(p));
      }
    if (near_list.empty()) continue;
    // One feature: its point and velocity from the weights; kept when the
    // ball is within reach of it, now or by the step's end.
    auto consider = [&](const std::int32_t* idx, const double* w, int n) {
      Vec3 p = Vec3::Zero(), vp = Vec3::Zero(), vp_pred = Vec3::Zero();
      for (int k = 0; k < n; ++k) {
        p += w[k] * s.x.col(idx[k]);
        vp += w[k] * s.v.col(idx[k]);
        vp_pred += w[k] * v_pred.col(idx[k]);
      }
      const Vec3 d = c - p;
      const double dist = d.norm();
      if (!(dist > 0.0)) return;
      const Vec3 nrm = d / dist;
      const double approach = -(vb - vp).dot(nrm);
      const double closing = std::max({0.0, approach, -(vb_pred - vp_pred).dot(nrm)});
      const double gap = dist - radius;
      if (gap >= m.epsilon_m + h * closing + fall) return;
      NetContact ct;
      ct.ball = static_cast<std::int32_t>(b);
      ct.n = n;
      for (int k = 0; k < n; ++k) {
        ct.knot[static_cast<std::size_t>(k)] = idx[k];
        ct.w[static_cast<std::size_t>(k)] = w[k];
      }
      ct.normal = nrm;
      ct.gap_m = gap;
      ct.approach_m_s = approach;
      ct.active = gap < m.epsilon_m || gap < h * approach;
      out.push_back(ct);
    };
    const double one = 1.0;
    for (std::int32_t p : near_list) consider(&p, &one, 1);
    for (std::size_t q = 0; q < strings.size(); ++q) {
      const std::int32_t ij[2] = {strings.i[q], strings.j[q]};
      if (!near[static_cast<std::size_t>(ij[0])] && !near[static_cast<std::size_t>(ij[1])]) continue;
      const double t = closest_on_segment(s.x.col(ij[0]), s.x.col(ij[1]), c);
      const double w[2] = {1.0 - t, t};
      if (t > 0.0 && t < 1.0) consider(ij, w, 2);
    }
    for (const auto& tri : m.cells) {
      if (!near[static_cast<std::size_t>(tri[0])] && !near[static_cast<std::size_t>(tri[1])] &&
          !near[static_cast<std::size_t>(tri[2])])
        continue;
      const Vec3 w = closest_on_triangle(s.x.col(tri[0]), s.x.col(tri[1]), s.x.col(tri[2]), c);
      if (w.maxCoeff() < 1.0) consider(tri.data(), w.data(), 3);
    }
    for (std::int32_t p : near_list) near[static_cast<std::size_t>(p)] = 0;
  }
}

}  // namespace swish
