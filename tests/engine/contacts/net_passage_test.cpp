// The centre-crossing test that keeps balls on their side of the net
// (keep_sides) and watches for passages (PassageWatch): a centre that
// crosses the net exactly at a knot, along a string or across a cell's
// diagonal is seen by a cell that holds that point, whether the ball or the
// net moves; a path that stays on one side is never a crossing.

#include "engine/contacts/net_passage.hpp"

#include <gtest/gtest.h>

#include "engine/net_builder.hpp"

namespace swish {
namespace {

using Vec3 = Eigen::Vector3d;

// The flat net of tests/engine/data/flatnet.toml: 15 x 15 knots 0.2 m
// apart from x, z = -1.4, at y = 1, its knots where the builder puts them
// (with their rounding).
NetGeometry flatnet() {
  NetSpec spec;
  spec.shape = NetShape::kFlat;
  spec.origin_m = {0, 1, 0};
  spec.size_m = {2.8, 0, 2.8};
  spec.points = {15, 1, 15};
  spec.pins = {"border"};
  return build_net(spec);
}

// How many cells see the centre cross from c0 to c1 while the net moves
// from x0 to x1.
int crossings(const NetGeometry& g, const Eigen::Matrix3Xd& x0, const Eigen::Matrix3Xd& x1, const Vec3& c0,
              const Vec3& c1) {
  int n = 0;
  for (const auto& t : g.cells) {
    double u = 0.0, side = 0.0;
    Vec3 w;
    if (centre_crossing(x0.col(t[0]), x0.col(t[1]), x0.col(t[2]), x1.col(t[0]), x1.col(t[1]), x1.col(t[2]), c0, c1, &u,
                        &side, &w)) {
      ++n;
      EXPECT_GE(u, 0.0);
      EXPECT_LE(u, 1.0);
      EXPECT_NEAR(w.sum(), 1.0, 1e-12);
      EXPECT_GE(w.minCoeff(), 0.0);
    }
  }
  return n;
}

// Every knot, every string's middle and every cell's centre (on its
// diagonal) of the net's inside: the points the strict test missed.
std::vector<Vec3> special_points(const NetGeometry& g) {
  std::vector<Vec3> out;
  for (const auto& t : g.cells)
    for (int k = 0; k < 3; ++k) {
      const Vec3 a = g.x.col(t[k]), b = g.x.col(t[(k + 1) % 3]);
      out.push_back(a);
      out.push_back(0.5 * (a + b));
    }
  return out;
}

bool inside(const Vec3& p) { return std::abs(p.x()) < 1.39 && std::abs(p.z()) < 1.39; }

TEST(NetPassage, ACentreThroughAKnotAStringOrADiagonalIsSeen) {
  const NetGeometry g = flatnet();
  int points = 0;
  for (const Vec3& p : special_points(g)) {
    if (!inside(p)) continue;
    ++points;
    // The ball falling through the resting net, straight and slanting.
    EXPECT_GE(crossings(g, g.x, g.x, p + Vec3(0, 0.1, 0), p - Vec3(0, 0.1, 0)), 1) << p.transpose();
    EXPECT_GE(crossings(g, g.x, g.x, p + Vec3(-0.07, 0.07, 0), p + Vec3(0.07, -0.07, 0)), 1) << p.transpose();
    // The net blown up past a resting ball.
    Eigen::Matrix3Xd lo = g.x, hi = g.x;
    lo.row(1).array() -= 0.1;
    hi.row(1).array() += 0.1;
    EXPECT_GE(crossings(g, lo, hi, p, p), 1) << p.transpose();
  }
  EXPECT_GT(points, 1000);
}

// Cells that turn and stretch in the step (a net struck hard): the
// centre's height over the cell is a cubic in time, and the crossing is
// where it is zero with the centre inside the cell. At the chord's root
// instead, a real crossing was taken to be outside the cell (missed), and a
// point outside it at its one real root to be inside (a false crossing).
// (Both found by a random search of cells moving up to a metre in a step;
// the roots checked by sampling the cubic at a million points.)
TEST(NetPassage, ACellThatTurnsInTheStepIsCrossedWhereTheCentreMeetsIt) {
  double u = 0.0, side = 0.0;
  Vec3 w;
  {
    const Vec3 a0(-0.89, 0.1, -1.19), b0(1.19, -0.09, -1.15), e0(-0.13, 0.03, 1.18);
    const Vec3 a1(-0.49, -0.05, -0.23), b1(0.59, 0.85, -0.41), e1(-0.01, 0, 0.4);
    const Vec3 c0(-0.37, 0.37, -0.5), c1(-0.37, -0.23, -0.5);
    ASSERT_TRUE(centre_crossing(a0, b0, e0, a1, b1, e1, c0, c1, &u, &side, &w));
    EXPECT_NEAR(u, 0.492256, 1e-5);  // the chord's root: 0.834
    const Vec3 a = a0 + u * (a1 - a0), b = b0 + u * (b1 - b0), e = e0 + u * (e1 - e0), c = c0 + u * (c1 - c0);
    EXPECT_NEAR((b - a).cross(e - a).normalized().dot(c - a), 0.0, 1e-9);
    EXPECT_NEAR((w[0] * a + w[1] * b + w[2] * e - c).norm(), 0.0, 1e-9);
    EXPECT_NEAR(w[0], 0.705167, 1e-5);
    EXPECT_EQ(side, -1.0);
  }
  {
    // Its one root at t = 0.837, with the centre outside the cell.
    const Vec3 a0(-0.71, -0.03, -0.79), b0(0.81, -0.2, -1.27), e0(0.0, -0.14, 1.02);
    const Vec3 a1(0.13, -0.66, -0.32), b1(0.15, 0.18, -0.95), e1(0.31, 0.06, 1.39);
    const Vec3 c0(-0.03, -0.13, 0.02), c1(-0.03, -0.73, 0.02);
    EXPECT_FALSE(centre_crossing(a0, b0, e0, a1, b1, e1, c0, c1, &u, &side, &w));
  }
}

TEST(NetPassage, APathOnOneSideIsNoCrossing) {
  const NetGeometry g = flatnet();
  for (const Vec3& p : special_points(g)) {
    if (!inside(p)) continue;
    // Down to the net and back, the ball resting on it, the net rising with
    // the ball above it.
    EXPECT_EQ(crossings(g, g.x, g.x, p + Vec3(0, 0.1, 0), p + Vec3(0, 1e-9, 0)), 0) << p.transpose();
    Eigen::Matrix3Xd hi = g.x;
    hi.row(1).array() += 0.05;
    EXPECT_EQ(crossings(g, g.x, hi, p + Vec3(0, 0.2, 0), p + Vec3(0, 0.3, 0)), 0) << p.transpose();
  }
}

}  // namespace
}  // namespace swish
