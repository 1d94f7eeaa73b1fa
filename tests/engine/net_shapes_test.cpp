// The round nets against their geometry, pins by selector on every shape,
// the frame along pinned open edges.

#include "engine/net_shapes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>

namespace swish {
namespace {

NetSpec cylinder(int around, int along, double top, double bottom, double length) {
  NetSpec s;
  s.shape = NetShape::kCylinder;
  s.origin_m = {0.5, 3.05, -1.0};
  s.points = {around, along, 0};
  s.radius_m = top;
  s.bottom_radius_m = bottom;
  s.length_m = length;
  s.pins = {"top"};
  s.faces.clear();
  return s;
}

const std::vector<std::int32_t>& set(const NetGeometry& g, const std::string& name) {
  for (const auto& [n, knots] : g.sets)
    if (n == name) return knots;
  static const std::vector<std::int32_t> none;
  ADD_FAILURE() << "no set " << name;
  return none;
}

std::size_t pinned(const NetGeometry& g) {
  return static_cast<std::size_t>(std::count(g.pinned.begin(), g.pinned.end(), 1));
}

// A frustum's springs have its geometry's lengths: around a ring the chord
// 2 r sin(pi / n), along it the slant, across a quad the diagonal of the
// trapezium, two rings down twice the slant, and two knots on around the
// chord of twice the angle.
TEST(NetShapes, AFrustumsRestLengthsAreItsGeometrys) {
  const int around = 12, along = 5;
  const double top = 0.2285, bottom = 0.15, length = 0.4;
  const NetGeometry g = build_net(cylinder(around, along, top, bottom, length));
  ASSERT_EQ(g.x.cols(), around * along);
  const double step = length / (along - 1), dr = (bottom - top) / (along - 1), slant = std::hypot(step, dr);
  auto radius = [&](std::int32_t k) { return top + dr * (k / around); };
  auto chord = [&](double r, int steps) { return 2.0 * r * std::sin(std::numbers::pi * steps / around); };
  // Structural: rings (around * along) and lines along (around * (along - 1)).
  ASSERT_EQ(g.springs[0].size(), static_cast<std::size_t>(around * along + around * (along - 1)));
  for (std::size_t s = 0; s < g.springs[0].size(); ++s) {
    const std::int32_t a = g.springs[0].i[s], b = g.springs[0].j[s];
    const double want = a / around == b / around ? chord(radius(a), 1) : slant;
    EXPECT_NEAR(g.springs[0].rest_m[s], want, 1e-12) << a << "-" << b;
  }
  EXPECT_EQ(g.springs[1].size(), static_cast<std::size_t>(2 * around * (along - 1)));
  for (std::size_t s = 0; s < g.springs[1].size(); ++s) {
    const std::int32_t a = std::min(g.springs[1].i[s], g.springs[1].j[s]);
    const double ra = radius(a), rb = ra + dr, half = std::numbers::pi / around;
    // The diagonal from angle 0 at radius ra to angle 2 half at radius rb.
    const double want = std::sqrt(ra * ra + rb * rb - 2 * ra * rb * std::cos(2 * half) + step * step);
    EXPECT_NEAR(g.springs[1].rest_m[s], want, 1e-12);
  }
  // Bending: two on around each ring, two rings down each line.
  ASSERT_EQ(g.springs[2].size(), static_cast<std::size_t>(around * along + around * (along - 2)));
  for (std::size_t s = 0; s < g.springs[2].size(); ++s) {
    const std::int32_t a = g.springs[2].i[s], b = g.springs[2].j[s];
    const double want = a / around == b / around ? chord(radius(a), 2) : 2.0 * slant;
    EXPECT_NEAR(g.springs[2].rest_m[s], want, 1e-12) << a << "-" << b;
  }
  EXPECT_EQ(g.cells.size(), static_cast<std::size_t>(2 * around * (along - 1)));
  // The top ring pinned and framed: a round rim of 12 capsules through its knots.
  EXPECT_EQ(set(g, "top").size(), static_cast<std::size_t>(around));
  EXPECT_EQ(set(g, "bottom").front(), around * (along - 1));
  EXPECT_EQ(set(g, "border").size(), static_cast<std::size_t>(2 * around));
  EXPECT_EQ(pinned(g), static_cast<std::size_t>(around));
  ASSERT_EQ(g.capsules.size(), static_cast<std::size_t>(around));
  for (const Capsule& c : g.capsules) {
    EXPECT_NEAR(c.a.y(), 3.05, 1e-12);
    EXPECT_NEAR((c.a - Eigen::Vector3d(0.5, 3.05, -1.0)).norm(), top, 1e-12);
  }
}

// A cone ends in one knot; a closed bottom adds rings inwards to a centre.
TEST(NetShapes, ConesAndClosedBottoms) {
  const NetGeometry cone = build_net(cylinder(8, 4, 0.3, 0.0, 0.6));
  EXPECT_EQ(cone.x.cols(), 8 * 3 + 1);
  EXPECT_EQ(set(cone, "bottom").size(), 1u);
  EXPECT_NEAR(cone.x.col(set(cone, "bottom")[0]).y(), 3.05 - 0.6, 1e-12);
  EXPECT_EQ(set(cone, "border").size(), 8u);  // the top ring only
  NetSpec closed = cylinder(10, 5, 0.25, 0.2, 0.4);
  closed.closed_bottom = true;
  const NetGeometry bag = build_net(closed);
  // Rings 0.1 m apart: the 0.2 m bottom closes in 2 steps, one ring and the centre.
  EXPECT_EQ(bag.x.cols(), 10 * 5 + 10 + 1);
  EXPECT_EQ(set(bag, "border").size(), 10u);
  EXPECT_LE(count_net(closed).knots, bag.x.cols() + 100);
  EXPECT_GE(count_net(closed).knots, bag.x.cols());
}

// A disc in rings: the centre, rings of knots; its border the outer ring.
// On a grid: the knots inside the circle, numbered as a flat net's.
TEST(NetShapes, DiscsInRingsAndOnAGrid) {
  NetSpec s;
  s.shape = NetShape::kDisc;
  s.origin_m = {0, 0.8, 0};
  s.radius_m = 1.5;
  s.points = {6, 24, 0};
  s.pins = {"border"};
  const NetGeometry rings = build_net(s);
  EXPECT_EQ(rings.x.cols(), 1 + 6 * 24);
  EXPECT_EQ(set(rings, "border").size(), 24u);
  for (std::int32_t k : set(rings, "border")) EXPECT_NEAR((rings.x.col(k) - s.origin_m).norm(), 1.5, 1e-12);
  EXPECT_EQ(set(rings, "centre"), std::vector<std::int32_t>{0});
  EXPECT_EQ(rings.capsules.size(), 24u);  // a round frame
  EXPECT_LE(rings.x.cols(), count_net(s).knots);
  s.disc_layout = DiscLayout::kGrid;
  s.points = {11, 0, 0};
  const NetGeometry grid = build_net(s);
  for (Eigen::Index k = 0; k < grid.x.cols(); ++k) {
    EXPECT_LE((grid.x.col(k) - s.origin_m).norm(), 1.5 + 1e-9);
    if (k > 0) {
      EXPECT_LE(grid.x(0, k - 1), grid.x(0, k));
    }
  }
  EXPECT_LE(grid.x.cols(), count_net(s).knots);
  EXPECT_EQ(grid.x.col(set(grid, "centre")[0]), s.origin_m);
  EXPECT_FALSE(set(grid, "border").empty());
}

// Each selector on each shape: indices, a box, the nearest knots.
TEST(NetShapes, SelectorsPinOnEveryShape) {
  NetSpec box;
  box.pins.clear();
  NetSpec flat;
  flat.shape = NetShape::kFlat;
  flat.points = {9, 1, 7};
  flat.pins.clear();
  NetSpec disc;
  disc.shape = NetShape::kDisc;
  disc.points = {4, 16, 0};
  disc.pins.clear();
  NetSpec cyl = cylinder(12, 6, 0.25, 0.15, 0.4);
  cyl.pins.clear();
  for (NetSpec* s : {&box, &flat, &disc, &cyl}) {
    SCOPED_TRACE(net_shape_name(s->shape));
    const NetGeometry plain = build_net(*s);
    const Eigen::Vector3d lo = plain.x.rowwise().minCoeff(), hi = plain.x.rowwise().maxCoeff();
    PinSelector knots;
    knots.knots = {0, 3, 3, 5};
    PinSelector upper;  // the knots in the top tenth
    upper.kind = PinSelector::Kind::kBox;
    upper.lo = lo;
    upper.lo.y() = hi.y() - 0.1 * (hi.y() - lo.y());
    upper.hi = hi;
    PinSelector near;
    near.kind = PinSelector::Kind::kNearest;
    near.point = plain.x.col(2) + Eigen::Vector3d(1e-4, 0, 0);
    near.count = 1;
    PinSelector outside = upper;
    outside.lo.y() = hi.y() + 1.0;
    outside.hi.y() = hi.y() + 2.0;
    s->selectors = {knots, upper, near, outside};
    const NetGeometry g = build_net(*s);
    ASSERT_EQ(g.selected.size(), 4u);
    EXPECT_EQ(g.selected[0], 4u);
    std::size_t in_box = 0;
    for (Eigen::Index k = 0; k < plain.x.cols(); ++k) in_box += plain.x(1, k) >= upper.lo.y();
    EXPECT_EQ(g.selected[1], in_box);
    EXPECT_GT(in_box, 0u);
    EXPECT_EQ(g.selected[2], 1u);
    EXPECT_EQ(g.selected[3], 0u);
    EXPECT_TRUE(g.pinned[0] && g.pinned[2] && g.pinned[3] && g.pinned[5]);
    std::set<std::int32_t> want{0, 2, 3, 5};
    for (Eigen::Index k = 0; k < plain.x.cols(); ++k)
      if (plain.x(1, k) >= upper.lo.y()) want.insert(static_cast<std::int32_t>(k));
    EXPECT_EQ(pinned(g), want.size());
  }
}

}  // namespace
}  // namespace swish
