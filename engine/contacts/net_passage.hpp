#pragma once
// Watches for balls passing through the net: the ball's centre crossing the
// net's local surface (one of its cell triangles, knots as they move) between
// two steps. A ball in contact keeps its centre a radius away from the
// surface, so a crossing is never a legal outcome, whatever the net's shape
// (a ball leaving a basket over its rim goes round the surface's border, not
// through a cell).

#include <Eigen/Core>
#include <vector>

#include "engine/model.hpp"
#include "engine/state.hpp"

namespace swish {

// Whether a point moving from c0 to c1 crosses triangle (a, b, e) moving
// from (a0, b0, e0) to (a1, b1, e1), everything linearly over the step.
// Where it does: *u, the fraction of the step, *side, +1 or -1 for the side
// of the triangle's normal (b - a) x (e - a) it started on, and *weights,
// the crossing point's barycentric weights.
bool centre_crossing(const Eigen::Vector3d& a0, const Eigen::Vector3d& b0, const Eigen::Vector3d& e0,
                     const Eigen::Vector3d& a1, const Eigen::Vector3d& b1, const Eigen::Vector3d& e1,
                     const Eigen::Vector3d& c0, const Eigen::Vector3d& c1, double* u, double* side,
                     Eigen::Vector3d* weights);

struct Passage {
  Eigen::Index ball;
  double t_s;         // the end of the step it happened in
  std::int32_t cell;  // index into Model::surface
};

class PassageWatch {
 public:
  explicit PassageWatch(const Model& model) : model_(model) {}
  // Call after every step (and once at the start); returns the passages
  // found since the previous call.
  const std::vector<Passage>& look(const State& s);
  // Every passage seen so far.
  const std::vector<Passage>& all() const { return all_; }

 private:
  const Model& model_;
  Eigen::Matrix3Xd x0_, bx0_, knot_lo_, knot_hi_;
  bool have_ = false;
  std::vector<Passage> found_, all_;
};

}  // namespace swish
