#pragma once
// Ball-net detection, the one place that finds which knots, strings and
// cells a ball meets (records in contact_record.hpp): the collision stage
// reads the records of a ball at the step's end (ball_net_records), the
// implicit solves those a ball touches or can reach within the step, a
// speculative contact (find_net_contacts), so that the net's tension answers
// the ball in the same solve that moves the net.

#include <Eigen/Core>
#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

#include "engine/contacts/contact_record.hpp"
#include "engine/geometry.hpp"
#include "engine/model.hpp"
#include "engine/state.hpp"

namespace swish {

// The longest string or cell edge at rest: the broad phase's reach.
double longest_net_edge(const Model& m);

// The broad phase's scratch: the knots within reach of the current ball.
struct NearKnots {
  std::vector<std::int32_t> list;
  std::vector<std::uint8_t> flag;  // per knot, 1 when in list
};

// What one ball's search found besides its records.
struct NetSearch {
  std::int64_t tested = 0;  // strings and cells whose closest point was computed
  std::size_t near = 0;     // knots within reach
  double nearest_cell2 =
      std::numeric_limits<double>::infinity();  // squared distance from the centre to the nearest tested cell
};

// The record of ball b at centre c for the point of weights w on knots idx
// of state s, its approach at s's speeds (active false); false when the
// point is the centre itself (no normal).
bool make_record(const Model& m, const State& s, Eigen::Index b, const Eigen::Vector3d& c, const std::int32_t* idx,
                 const double* w, int n, ContactRecord& r);

// Ball b's features of the net, each handed to visit(const ContactRecord&)
// as it is reached: every knot within `reach` of its centre; every string
// with an end within reach whose closest point lies strictly between its
// ends; every cell with a corner within reach whose closest point lies off
// its corners (a corner is a knot, an edge's point a string's or, on the
// diagonal, the cell's own). Knots, then strings, then cells, each in index
// order, or each reversed when `reverse` (impulses answered one after
// another favour the first).
// Each record is made from the state as it is when reached, so a visitor
// that answers each at once (the collision stage's impulses) meets the net
// as the earlier answers left it. A string's closest point is to the centre
// where the search began, a cell's to the centre now: the collision stage's
// rule from before the records (either way round moves state hashes of the
// 2 s table; NOTES.md).
template <typename Visit>
NetSearch visit_net_features(const Model& m, const State& s, Eigen::Index b, double reach, bool reverse,
                             NearKnots& near, Visit&& visit);

// Appends ball b's records (visit_net_features) to out.
NetSearch ball_net_records(const Model& m, const State& s, Eigen::Index b, double reach, NearKnots& near,
                           std::vector<ContactRecord>& out);

// The records of every ball with the net at state s for a step of h:
// features within radius + epsilon, or within what the ball and the point
// can close in the step at the start's speeds or at the speeds v_pred,
// bv_pred (the knots' and balls', predicted for the step's end: a net
// sprung back by its tension closes on a ball faster than it moved at the
// start). Those touching or closing their gap within the step at the
// start's speeds are active.
// `longest` is longest_net_edge(m).
void find_net_contacts(const Model& m, const State& s, const Eigen::Matrix3Xd& v_pred, const Eigen::Matrix3Xd& bv_pred,
                       double h, double longest, std::vector<ContactRecord>& out);

template <typename Visit>
NetSearch visit_net_features(const Model& m, const State& s, Eigen::Index b, double reach, bool reverse,
                             NearKnots& near, Visit&& visit) {
  NetSearch found;
  const Eigen::Index np = s.x.cols();
  near.flag.assign(static_cast<std::size_t>(np), 0);
  near.list.clear();
  const Eigen::Vector3d c = s.bx.col(b);
  for (Eigen::Index p = 0; p < np; ++p)
    if ((s.x.col(p) - c).squaredNorm() < reach * reach) {
      near.list.push_back(static_cast<std::int32_t>(p));
      near.flag[static_cast<std::size_t>(p)] = 1;
    }
  found.near = near.list.size();
  if (near.list.empty()) return found;
  auto is_near = [&](std::int32_t p) { return near.flag[static_cast<std::size_t>(p)] != 0; };
  auto order = [reverse](std::size_t q, std::size_t n) { return reverse ? n - 1 - q : q; };
  ContactRecord r;
  const double one = 1.0;
  const std::size_t nk = near.list.size();
  for (std::size_t q = 0; q < nk; ++q)
    if (make_record(m, s, b, c, &near.list[order(q, nk)], &one, 1, r)) visit(r);
  const auto& strings = m.springs[static_cast<int>(SpringKind::kStructural)];
  const std::size_t ns = strings.size(), nc = m.cells.size();
  for (std::size_t q = 0; q < ns; ++q) {
    const std::size_t k = order(q, ns);
    const std::int32_t ij[2] = {strings.i[k], strings.j[k]};
    if (!is_near(ij[0]) && !is_near(ij[1])) continue;
    ++found.tested;
    const double t = closest_on_segment(s.x.col(ij[0]), s.x.col(ij[1]), c);
    const double w[2] = {1.0 - t, t};
    if (t > 0.0 && t < 1.0 && make_record(m, s, b, c, ij, w, 2, r)) visit(r);
  }
  for (std::size_t q = 0; q < nc; ++q) {
    const auto& tri = m.cells[order(q, nc)];
    if (!is_near(tri[0]) && !is_near(tri[1]) && !is_near(tri[2])) continue;
    ++found.tested;
    const Eigen::Vector3d now = s.bx.col(b);
    const Eigen::Vector3d w = closest_on_triangle(s.x.col(tri[0]), s.x.col(tri[1]), s.x.col(tri[2]), now);
    found.nearest_cell2 =
        std::min(found.nearest_cell2,
                 (w[0] * s.x.col(tri[0]) + w[1] * s.x.col(tri[1]) + w[2] * s.x.col(tri[2]) - c).squaredNorm());
    if (w.maxCoeff() < 1.0 && make_record(m, s, b, now, tri.data(), w.data(), 3, r)) visit(r);
  }
  return found;
}

}  // namespace swish
