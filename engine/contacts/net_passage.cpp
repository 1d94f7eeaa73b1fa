#include "engine/contacts/net_passage.hpp"

#include <algorithm>
#include <cmath>

namespace swish {

namespace {

using Vec3 = Eigen::Vector3d;

}  // namespace

bool centre_crossing(const Vec3& a0, const Vec3& b0, const Vec3& e0, const Vec3& a1, const Vec3& b1, const Vec3& e1,
                     const Vec3& c0, const Vec3& c1, double* u, double* side, Vec3* weights) {
  const Vec3 lo = c0.cwiseMin(c1), hi = c0.cwiseMax(c1);
  // Broad phase: the path's box against the triangle's box over the step.
  const Vec3 tlo = a0.cwiseMin(b0).cwiseMin(e0).cwiseMin(a1).cwiseMin(b1).cwiseMin(e1);
  const Vec3 thi = a0.cwiseMax(b0).cwiseMax(e0).cwiseMax(a1).cwiseMax(b1).cwiseMax(e1);
  if ((hi.array() < tlo.array()).any() || (lo.array() > thi.array()).any()) return false;
  const double s0 = (b0 - a0).cross(e0 - a0).dot(c0 - a0);
  const double s1 = (b1 - a1).cross(e1 - a1).dot(c1 - a1);
  if (!((s0 > 0.0 && s1 < 0.0) || (s0 < 0.0 && s1 > 0.0))) return false;
  // Where the side changed: inside the triangle there, by the signs of the
  // three sub-triangles' normals against the triangle's own.
  const double t = s0 / (s0 - s1);
  const Vec3 a = a0 + t * (a1 - a0), b = b0 + t * (b1 - b0), e = e0 + t * (e1 - e0), p = c0 + t * (c1 - c0);
  const Vec3 n = (b - a).cross(e - a);
  const double wa = n.dot((e - b).cross(p - b)), wb = n.dot((a - e).cross(p - e)), we = n.dot((b - a).cross(p - a));
  if (wa < 0.0 || wb < 0.0 || we < 0.0) return false;
  const double sum = wa + wb + we;
  if (!(sum > 0.0)) return false;
  *u = t;
  *side = s0 > 0.0 ? 1.0 : -1.0;
  *weights = Vec3(wa, wb, we) / sum;
  return true;
}

const std::vector<Passage>& PassageWatch::look(const State& s) {
  found_.clear();
  const Eigen::Index nb_old = have_ ? bx0_.cols() : 0;
  const auto& cells = model_.surface;
  for (Eigen::Index b = 0; b < std::min(nb_old, s.bx.cols()); ++b) {
    const Vec3 c0 = bx0_.col(b), c1 = s.bx.col(b);
    for (std::size_t q = 0; q < cells.size(); ++q) {
      const auto& t = cells[q];
      double u, side;
      Vec3 w;
      if (centre_crossing(x0_.col(t[0]), x0_.col(t[1]), x0_.col(t[2]), s.x.col(t[0]), s.x.col(t[1]), s.x.col(t[2]), c0,
                          c1, &u, &side, &w))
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
