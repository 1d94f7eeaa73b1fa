// Nets as the reference describes them.

#include "engine/net_builder.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace swish {
namespace {

std::size_t pinned(const NetGeometry& g) {
  std::size_t n = 0;
  for (auto p : g.pinned) n += p;
  return n;
}

TEST(NetBuilder, ReferenceBasketHas604ParticlesAnd92Pinned) {
  const NetGeometry g = build_net(NetSpec{});
  EXPECT_EQ(g.x.cols(), 604);
  EXPECT_EQ(pinned(g), 92u);
  // y spans -0.5 .. 2.5 and x about 0.89 .. 2.89, spacing about 0.22.
  EXPECT_NEAR(g.x.row(1).minCoeff(), -0.5, 1e-12);
  EXPECT_NEAR(g.x.row(1).maxCoeff(), 2.5, 1e-12);
  EXPECT_NEAR(g.x.row(0).minCoeff(), 2.0 - 10.0 / 9.0, 1e-12);
  EXPECT_NEAR(g.x.row(0).maxCoeff(), 2.0 + 8.0 / 9.0, 1e-12);
  EXPECT_NEAR(g.springs[0].rest_m[0], 3.0 / 14.0, 1e-12);
  // Frame: four rim bars and four legs reaching the ground at y = -1.
  EXPECT_EQ(g.capsules.size(), 8u);
  double lowest = 1e9;
  for (const auto& c : g.capsules) lowest = std::min({lowest, c.a.y(), c.b.y()});
  EXPECT_NEAR(lowest, -1.0, 1e-12);
}

TEST(NetBuilder, GoalNetHas1357ParticlesAnd211Pinned) {
  NetSpec s;
  s.origin_m = {0, 0.6, 0};
  s.size_m = {2, 3, 8};
  s.points = {10, 20, 35};
  s.faces = {"x+", "y+", "z-", "z+"};
  s.pins = {"edges"};
  const NetGeometry g = build_net(s);
  EXPECT_EQ(g.x.cols(), 1357);
  EXPECT_EQ(pinned(g), 211u);
}

TEST(NetBuilder, SpringsAreUniquePairsOfTheRightLengths) {
  const NetGeometry g = build_net(NetSpec{});
  std::set<std::pair<int, int>> seen;
  const double dx = 2.0 / 9.0, dy = 3.0 / 14.0;
  for (int k = 0; k < kSpringKinds; ++k)
    for (std::size_t n = 0; n < g.springs[k].size(); ++n) {
      const int a = std::min(g.springs[k].i[n], g.springs[k].j[n]), b = std::max(g.springs[k].i[n], g.springs[k].j[n]);
      EXPECT_TRUE(seen.insert({a, b}).second) << "duplicate spring " << a << "-" << b;
      const double l = g.springs[k].rest_m[n];
      if (k == 0) {
        EXPECT_TRUE(std::abs(l - dx) < 1e-12 || std::abs(l - dy) < 1e-12);
      }
      if (k == 1) {
        EXPECT_TRUE(std::abs(l - std::hypot(dx, dy)) < 1e-12 || std::abs(l - std::hypot(dx, dx)) < 1e-12);
      }
      if (k == 2) {
        EXPECT_TRUE(std::abs(l - 2 * dx) < 1e-12 || std::abs(l - 2 * dy) < 1e-12);
      }
    }
}

TEST(NetBuilder, FlatNetSpringCountsFollowTheGrid) {
  NetSpec s;
  s.shape = NetShape::kFlat;
  s.size_m = {1, 0, 1};
  s.points = {8, 1, 5};
  s.pins = {"corners"};
  const NetGeometry g = build_net(s);
  EXPECT_EQ(g.x.cols(), 40);
  EXPECT_EQ(pinned(g), 4u);
  EXPECT_EQ(g.springs[0].size(), 7u * 5 + 8 * 4);  // structural
  EXPECT_EQ(g.springs[1].size(), 2u * 7 * 4);      // shear
  EXPECT_EQ(g.springs[2].size(), 6u * 5 + 8 * 3);  // bending
  EXPECT_TRUE(g.capsules.empty());                 // corners pin no whole edge
}

TEST(NetBuilder, DisabledSpringKindsAreEmpty) {
  NetSpec s;
  s.springs[1].enabled = false;
  s.springs[2].enabled = false;
  const NetGeometry g = build_net(s);
  EXPECT_GT(g.springs[0].size(), 0u);
  EXPECT_EQ(g.springs[1].size(), 0u);
  EXPECT_EQ(g.springs[2].size(), 0u);
}

TEST(NetBuilder, HammockPinsTwoEdgesAndGetsTwoBars) {
  NetSpec s;
  s.shape = NetShape::kFlat;
  s.size_m = {2, 0, 1};
  s.points = {21, 1, 11};
  s.pins = {"edge_x-", "edge_x+"};
  const NetGeometry g = build_net(s);
  EXPECT_EQ(pinned(g), 22u);
  ASSERT_EQ(g.capsules.size(), 6u);  // two bars, a leg from each of their four ends
  s.frame_legs = false;
  EXPECT_EQ(build_net(s).capsules.size(), 2u);
}

// A flat net's legs: straight down from each distinct end of the bars to the
// floor, the bars first and unchanged; none from an end at or below it.
TEST(NetBuilder, FlatFramesStandOnLegsToTheFloor) {
  NetSpec s;
  s.shape = NetShape::kFlat;
  s.origin_m = {1.0, 0.5, -2.0};
  s.size_m = {3, 0, 2};
  s.points = {7, 1, 5};
  s.pins = {"border"};
  s.frame_radius_m = 0.04;
  s.legs_to_y_m = -0.75;
  const NetGeometry g = build_net(s);
  ASSERT_EQ(g.capsules.size(), 8u);  // four bars, four corners
  for (std::size_t k = 4; k < 8; ++k) {
    const Capsule& leg = g.capsules[k];
    EXPECT_EQ(leg.a.y(), -0.75);
    EXPECT_EQ(leg.b.y(), 0.5);
    EXPECT_EQ(leg.a.x(), leg.b.x());
    EXPECT_EQ(leg.a.z(), leg.b.z());
    EXPECT_EQ(std::abs(leg.b.x() - 1.0), 1.5);
    EXPECT_EQ(std::abs(leg.b.z() + 2.0), 1.0);
    EXPECT_EQ(leg.radius_m, 0.04);
    for (std::size_t j = 4; j < k; ++j) EXPECT_NE(g.capsules[j].b, leg.b);
  }
  s.frame_legs = false;
  const NetGeometry bars = build_net(s);
  ASSERT_EQ(bars.capsules.size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) EXPECT_EQ(bars.capsules[k].a, g.capsules[k].a);
  s.frame_legs = true;
  s.legs_to_y_m = 0.5;  // the floor at the frame's height: nothing to stand on
  EXPECT_EQ(build_net(s).capsules.size(), 4u);
}

TEST(NetBuilder, RejectsEmptyNets) {
  NetSpec s;
  s.points = {1, 15, 10};
  EXPECT_THROW(build_net(s), std::invalid_argument);
  NetSpec f;
  f.faces.clear();
  EXPECT_THROW(build_net(f), std::invalid_argument);
}

}  // namespace
}  // namespace swish

namespace swish {
namespace {

// count_net predicts what build_net makes: knots exactly, springs and cells
// as upper bounds; every face set and spring kind.
TEST(NetBuilder, CountsPredictTheBuiltNet) {
  const std::vector<std::vector<std::string>> face_sets = {
      {"x-", "x+", "z-", "z+", "y-"}, {"x-", "x+", "y-", "y+", "z-", "z+"}, {"y-"}, {"z+"}, {"x-", "z-"}};
  for (const auto& faces : face_sets)
    for (const std::array<int, 3>& pts : {std::array<int, 3>{2, 2, 2}, {3, 7, 5}, {10, 15, 10}, {2, 40, 3}}) {
      NetSpec s;
      s.faces = faces;
      s.points = pts;
      s.springs[2].enabled = pts[0] % 2 == 1;
      const NetCounts c = count_net(s);
      const NetGeometry g = build_net(s);
      EXPECT_EQ(c.knots, g.x.cols()) << pts[0] << "x" << pts[1] << "x" << pts[2];
      std::int64_t springs = 0;
      for (const auto& set : g.springs) springs += static_cast<std::int64_t>(set.i.size());
      EXPECT_GE(c.springs, springs);
      EXPECT_GE(c.cells, static_cast<std::int64_t>(g.cells.size()));
    }
  NetSpec flat;
  flat.shape = NetShape::kFlat;
  flat.points = {13, 1, 9};
  flat.pins = {"corners"};
  flat.faces.clear();
  const NetGeometry g = build_net(flat);
  EXPECT_EQ(count_net(flat).knots, g.x.cols());
  EXPECT_EQ(count_net(flat).cells, static_cast<std::int64_t>(g.cells.size()));
}

// The counts of grids far too big to build stay exact in 64 bits (the
// builder's int arithmetic once wrapped at 2048^3).
TEST(NetBuilder, CountsOfHugeGridsDoNotOverflow) {
  NetSpec s;
  s.points = {2048, 2048, 2048};
  s.faces = {"x-", "x+", "y-", "y+", "z-", "z+"};
  const std::int64_t n = 2048;
  EXPECT_EQ(count_net(s).knots, n * n * n - (n - 2) * (n - 2) * (n - 2));
  s.points = {4096, 4096, 4096};  // 4096^3 is past 2^31 by 32 times
  const std::int64_t m = 4096;
  EXPECT_EQ(count_net(s).knots, m * m * m - (m - 2) * (m - 2) * (m - 2));
  EXPECT_EQ(count_net(s).index_rows, m * m);
}

// A box net's knots are its faces' points only, in (i, j, k) order: the
// knots of a closed 4 x 4 x 4 box are the 56 of its surface, the first
// ones along x = 0 (i = 0: the whole face).
TEST(NetBuilder, BoxNetsStoreTheirSurfaceOnly) {
  NetSpec s;
  s.points = {4, 4, 4};
  s.faces = {"x-", "x+", "y-", "y+", "z-", "z+"};
  s.origin_m = {0, 0, 0};
  s.size_m = {3, 3, 3};
  const NetGeometry g = build_net(s);
  ASSERT_EQ(g.x.cols(), 56);
  for (int p = 0; p < 16; ++p) EXPECT_NEAR(g.x(0, p), -2.0, 1e-12);  // (idx - N/2) * 1 at i = 0
  // Row (1, 0) lies on y = 0: whole, ids 16..19. Row (1, 1) has only its
  // ends on the z faces: ids 20 (k = 0) and 21 (k = 3).
  EXPECT_EQ(g.x.col(20), Eigen::Vector3d(-1.0, -1.0, -2.0));
  EXPECT_EQ(g.x.col(21), Eigen::Vector3d(-1.0, -1.0, 1.0));
}

}  // namespace
}  // namespace swish
