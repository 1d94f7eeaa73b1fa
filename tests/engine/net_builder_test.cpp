// Nets as the reference describes them.

#include "net_builder.hpp"

#include <gtest/gtest.h>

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
      if (k == 0) { EXPECT_TRUE(std::abs(l - dx) < 1e-12 || std::abs(l - dy) < 1e-12); }
      if (k == 1) { EXPECT_TRUE(std::abs(l - std::hypot(dx, dy)) < 1e-12 || std::abs(l - std::hypot(dx, dx)) < 1e-12); }
      if (k == 2) { EXPECT_TRUE(std::abs(l - 2 * dx) < 1e-12 || std::abs(l - 2 * dy) < 1e-12); }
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
  EXPECT_EQ(g.springs[0].size(), 7u * 5 + 8 * 4);    // structural
  EXPECT_EQ(g.springs[1].size(), 2u * 7 * 4);        // shear
  EXPECT_EQ(g.springs[2].size(), 6u * 5 + 8 * 3);    // bending
  EXPECT_TRUE(g.capsules.empty());                    // corners pin no whole edge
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
  EXPECT_EQ(g.capsules.size(), 2u);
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
