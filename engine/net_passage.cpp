#include "net_passage.hpp"

#include <algorithm>
#include <cmath>

namespace swish {

namespace {

using Vec3 = Eigen::Vector3d;

// Whether p lies inside triangle abc (in its plane's projection), by the
// signs of the three sub-triangles' normals against the triangle's own.
bool inside(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& p) {
  const Vec3 n = (b - a).cross(c - a);
  return n.dot((b - a).cross(p - a)) >= 0.0 && n.dot((c - b).cross(p - b)) >= 0.0 &&
         n.dot((a - c).cross(p - c)) >= 0.0;
}

}  // namespace

const std::vector<Passage>& PassageWatch::look(const State& s) {
  found_.clear();
  const Eigen::Index nb_old = have_ ? bx0_.cols() : 0;
  const auto& cells = model_.surface;
  for (Eigen::Index b = 0; b < std::min(nb_old, s.bx.cols()); ++b) {
    const Vec3 c0 = bx0_.col(b), c1 = s.bx.col(b);
    const Vec3 lo = c0.cwiseMin(c1), hi = c0.cwiseMax(c1);
    for (std::size_t q = 0; q < cells.size(); ++q) {
      const auto& t = cells[q];
      const Vec3 a0 = x0_.col(t[0]), b0 = x0_.col(t[1]), e0 = x0_.col(t[2]);
      const Vec3 a1 = s.x.col(t[0]), b1 = s.x.col(t[1]), e1 = s.x.col(t[2]);
      // Broad phase: the path's box against the triangle's box over the step.
      const Vec3 tlo = a0.cwiseMin(b0).cwiseMin(e0).cwiseMin(a1).cwiseMin(b1).cwiseMin(e1);
      const Vec3 thi = a0.cwiseMax(b0).cwiseMax(e0).cwiseMax(a1).cwiseMax(b1).cwiseMax(e1);
      if ((hi.array() < tlo.array()).any() || (lo.array() > thi.array()).any()) continue;
      const double s0 = (b0 - a0).cross(e0 - a0).dot(c0 - a0);
      const double s1 = (b1 - a1).cross(e1 - a1).dot(c1 - a1);
      if (!((s0 > 0.0 && s1 < 0.0) || (s0 < 0.0 && s1 > 0.0))) continue;
      // Where the side changed, everything moving linearly over the step.
      const double u = s0 / (s0 - s1);
      auto at = [u](const Vec3& p0, const Vec3& p1) -> Vec3 { return p0 + u * (p1 - p0); };
      if (inside(at(a0, a1), at(b0, b1), at(e0, e1), at(c0, c1)))
        found_.push_back({b, s.t_s, static_cast<std::int32_t>(q)});
    }
  }
  all_.insert(all_.end(), found_.begin(), found_.end());
  x0_ = s.x;
  bx0_ = s.bx;
  have_ = true;
  return found_;
}

}  // namespace swish
