#include "engine/contacts/net_passage.hpp"

#include <algorithm>
#include <cmath>

namespace swish {

namespace {

using Vec3 = Eigen::Vector3d;

// Whether the centre at t of the step lies inside the triangle then (its
// weights there in *weights). A point on an edge or a corner belongs to
// every cell that shares it (a tolerance of rounding's order): exactly
// there, across a diagonal or through a knot, the strict test refused it in
// every cell, and a ball crossed unseen.
bool inside_at(const Vec3& a0, const Vec3& b0, const Vec3& e0, const Vec3& a1, const Vec3& b1, const Vec3& e1,
               const Vec3& c0, const Vec3& c1, double t, Vec3* weights) {
  const Vec3 a = a0 + t * (a1 - a0), b = b0 + t * (b1 - b0), e = e0 + t * (e1 - e0), p = c0 + t * (c1 - c0);
  const Vec3 n = (b - a).cross(e - a);
  double wa = n.dot((e - b).cross(p - b)), wb = n.dot((a - e).cross(p - e)), we = n.dot((b - a).cross(p - a));
  const double tol = -1e-9 * (std::abs(wa) + std::abs(wb) + std::abs(we));
  if (wa < tol || wb < tol || we < tol) return false;
  wa = std::max(wa, 0.0);
  wb = std::max(wb, 0.0);
  we = std::max(we, 0.0);
  const double sum = wa + wb + we;
  if (!(sum > 0.0)) return false;
  *weights = Vec3(wa, wb, we) / sum;
  return true;
}

}  // namespace

bool centre_crossing(const Vec3& a0, const Vec3& b0, const Vec3& e0, const Vec3& a1, const Vec3& b1, const Vec3& e1,
                     const Vec3& c0, const Vec3& c1, double* u, double* side, Vec3* weights) {
  const Vec3 lo = c0.cwiseMin(c1), hi = c0.cwiseMax(c1);
  // Broad phase: the path's box against the triangle's box over the step.
  const Vec3 tlo = a0.cwiseMin(b0).cwiseMin(e0).cwiseMin(a1).cwiseMin(b1).cwiseMin(e1);
  const Vec3 thi = a0.cwiseMax(b0).cwiseMax(e0).cwiseMax(a1).cwiseMax(b1).cwiseMax(e1);
  if ((hi.array() < tlo.array()).any() || (lo.array() > thi.array()).any()) return false;
  // The centre's height over the triangle's plane, everything moving
  // linearly over the step: a cubic in t, whose sign at the ends says
  // whether the centre changed sides.
  auto height = [&](double t) {
    const Vec3 a = a0 + t * (a1 - a0), b = b0 + t * (b1 - b0), e = e0 + t * (e1 - e0), c = c0 + t * (c1 - c0);
    return (b - a).cross(e - a).dot(c - a);
  };
  const double s0 = height(0.0), s1 = height(1.0);
  if (!((s0 > 0.0 && s1 < 0.0) || (s0 < 0.0 && s1 > 0.0))) return false;
  // Where the side changed: at a root of the cubic inside the triangle.
  // There are one or three roots (the sign changes between the ends); the
  // chord's root alone put the crossing point of a cell that turned in the
  // step outside it, and one root alone may be one outside the triangle.
  // The cubic, from four samples; its monotone pieces split at the roots of
  // its derivative; a root in each piece whose ends differ in sign, by
  // bisection; the first whose point is inside the triangle.
  const double h13 = height(1.0 / 3.0), h23 = height(2.0 / 3.0);
  // height(t) = k0 + k1 t + k2 t^2 + k3 t^3 through (0, s0), (1/3, h13), (2/3, h23), (1, s1).
  const double k0 = s0;
  const double k3 = 4.5 * (s1 - 3.0 * h23 + 3.0 * h13 - s0);
  const double k2 = 4.5 * (h23 - 2.0 * h13 + s0) - k3;
  const double k1 = s1 - k0 - k2 - k3;
  double cuts[4] = {0.0, 1.0, 1.0, 1.0};
  int n_cuts = 1;
  {
    // 3 k3 t^2 + 2 k2 t + k1 = 0
    const double qa = 3.0 * k3, qb = 2.0 * k2, qc = k1;
    double roots[2];
    int n_roots = 0;
    if (std::abs(qa) > 1e-300) {
      const double disc = qb * qb - 4.0 * qa * qc;
      if (disc >= 0.0) {
        const double sq = std::sqrt(disc);
        roots[n_roots++] = (-qb - sq) / (2.0 * qa);
        roots[n_roots++] = (-qb + sq) / (2.0 * qa);
      }
    } else if (std::abs(qb) > 1e-300) {
      roots[n_roots++] = -qc / qb;
    }
    if (n_roots == 2 && roots[0] > roots[1]) std::swap(roots[0], roots[1]);
    for (int k = 0; k < n_roots; ++k)
      if (roots[k] > 0.0 && roots[k] < 1.0) cuts[n_cuts++] = roots[k];
    cuts[n_cuts++] = 1.0;
  }
  for (int piece = 0; piece + 1 < n_cuts; ++piece) {
    double t_lo = cuts[piece], t_hi = cuts[piece + 1];
    double s_lo = piece == 0 ? s0 : height(t_lo);
    const double s_hi = piece + 2 == n_cuts ? s1 : height(t_hi);
    if (s_lo == 0.0)
      t_hi = t_lo;  // a root at the piece's start
    else if (s_hi != 0.0 && (s_lo > 0.0) == (s_hi > 0.0))
      continue;
    for (int k = 0; k < 60 && t_hi - t_lo > 1e-14; ++k) {
      const double mid = 0.5 * (t_lo + t_hi), sm = height(mid);
      if (sm != 0.0 && (sm > 0.0) == (s_lo > 0.0)) {
        t_lo = mid;
        s_lo = sm;
      } else {
        t_hi = mid;
      }
    }
    const double t = 0.5 * (t_lo + t_hi);
    if (inside_at(a0, b0, e0, a1, b1, e1, c0, c1, t, weights)) {
      *u = t;
      *side = s0 > 0.0 ? 1.0 : -1.0;
      return true;
    }
  }
  return false;
}

const std::vector<Passage>& PassageWatch::look(const State& s) {
  found_.clear();
  const Eigen::Index nb = have_ ? std::min(bx0_.cols(), s.bx.cols()) : 0;
  const auto& cells = model_.surface;
  if (nb > 0 && !cells.empty()) {
    // Each knot's box over the step once, each cell's from its knots', and
    // only a cell whose box meets a centre's path is tested (centre_crossing
    // needs the centre inside the cell, so within its box): the tests' watch
    // over every step of the hard cases had cost four times the step.
    knot_lo_ = x0_.cwiseMin(s.x);
    knot_hi_ = x0_.cwiseMax(s.x);
    for (std::size_t q = 0; q < cells.size(); ++q) {
      const auto& t = cells[q];
      const Vec3 lo = knot_lo_.col(t[0]).cwiseMin(knot_lo_.col(t[1])).cwiseMin(knot_lo_.col(t[2]));
      const Vec3 hi = knot_hi_.col(t[0]).cwiseMax(knot_hi_.col(t[1])).cwiseMax(knot_hi_.col(t[2]));
      for (Eigen::Index b = 0; b < nb; ++b) {
        const Vec3 c0 = bx0_.col(b), c1 = s.bx.col(b);
        if ((c0.cwiseMax(c1).array() < lo.array()).any() || (c0.cwiseMin(c1).array() > hi.array()).any()) continue;
        double u, side;
        Vec3 w;
        if (centre_crossing(x0_.col(t[0]), x0_.col(t[1]), x0_.col(t[2]), s.x.col(t[0]), s.x.col(t[1]), s.x.col(t[2]),
                            c0, c1, &u, &side, &w))
          found_.push_back({b, s.t_s, static_cast<std::int32_t>(q)});
      }
    }
    // Ball by ball, each ball's cells in order, as they are reported.
    std::sort(found_.begin(), found_.end(),
              [](const Passage& a, const Passage& b) { return a.ball != b.ball ? a.ball < b.ball : a.cell < b.cell; });
  }
  all_.insert(all_.end(), found_.begin(), found_.end());
  x0_ = s.x;
  bx0_ = s.bx;
  have_ = true;
  return found_;
}

}  // namespace swish
