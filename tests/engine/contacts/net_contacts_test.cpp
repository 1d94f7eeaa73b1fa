// Ball-net detection, the records every consumer reads: which knots,
// strings and cells a ball meets, each point's weights, normal, gap and
// approach, in the order the collision stage answers them.

#include "engine/contacts/net_contacts.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "tests/engine/contacts/contact_test_support.hpp"
#include "tests/engine/test_models.hpp"

namespace swish {
namespace {

using test::ball_at;
using test::with_all_balls;

// A unit square in the x-z plane at y = 0: knots 0 (0,0), 1 (1,0), 2 (0,1),
// 3 (1,1) as (x, z); strings along its four sides; two cells split along
// the diagonal 0-3.
Model square(const Eigen::Vector3d& ball, const Eigen::Vector3d& ball_v, double radius) {
  Eigen::Matrix3Xd x(3, 4);
  x << 0, 1, 0, 1, 0, 0, 0, 0, 0, 0, 1, 1;
  Model m = test::particles(x, 0.5, {Effect::kBallNet});
  auto& strings = m.springs[static_cast<int>(SpringKind::kStructural)];
  strings.i = {0, 0, 1, 2};
  strings.j = {1, 2, 3, 3};
  strings.rest_m = {1, 1, 1, 1};
  m.cells = {{0, 1, 3}, {0, 3, 2}};
  m.finalize();
  m.throws = {ball_at(ball, ball_v, radius, 1.0)};
  return m;
}

Eigen::Vector3d point_of(const State& s, const ContactRecord& r) {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (int k = 0; k < r.n; ++k) p += r.w[static_cast<std::size_t>(k)] * s.x.col(r.knot[static_cast<std::size_t>(k)]);
  return p;
}

TEST(NetContacts, EachRecordIsItsFeaturesClosestPointWithItsNormalAndGap) {
  // Over the first cell (x > z), moving down at 2 m/s.
  const Eigen::Vector3d c(0.7, 0.25, 0.2);
  const Model m = square(c, {0, -2, 0}, 0.2);
  const State s = with_all_balls(m);
  NearKnots near;
  std::vector<ContactRecord> out;
  const NetSearch found = ball_net_records(m, s, 0, 10.0, near, out);
  EXPECT_EQ(found.near, 4u);
  EXPECT_EQ(found.tested, 6);  // four strings, two cells
  // Knots 0-3; the four strings, each met inside; the cells: the first
  // under the ball, the second at its diagonal.
  ASSERT_EQ(out.size(), 10u);
  std::vector<int> kinds;
  for (const ContactRecord& r : out) kinds.push_back(r.n);
  EXPECT_EQ(kinds, (std::vector<int>{1, 1, 1, 1, 2, 2, 2, 2, 3, 3}));
  for (const ContactRecord& r : out) {
    const Eigen::Vector3d p = point_of(s, r);
    EXPECT_LT((r.point - p).norm(), 1e-15);
    const double dist = (c - p).norm();
    EXPECT_NEAR(r.gap_m, dist - 0.2, 1e-15);
    EXPECT_LT((r.normal - (c - p) / dist).norm(), 1e-15);
    EXPECT_NEAR(r.approach_m_s, 2.0 * r.normal.y(), 1e-15);  // the ball closes at 2 m/s along -y
    EXPECT_FALSE(r.active);
  }
  // Strings in index order: 0-1, 0-2, 1-3, 2-3.
  EXPECT_LT((out[4].point - Eigen::Vector3d(0.7, 0, 0)).norm(), 1e-15);
  EXPECT_LT((out[5].point - Eigen::Vector3d(0, 0, 0.2)).norm(), 1e-15);
  EXPECT_LT((out[6].point - Eigen::Vector3d(1, 0, 0.2)).norm(), 1e-15);
  EXPECT_LT((out[7].point - Eigen::Vector3d(0.7, 0, 1)).norm(), 1e-15);
  EXPECT_LT((out[8].point - Eigen::Vector3d(0.7, 0, 0.2)).norm(), 1e-15);  // straight below
  EXPECT_NEAR(out[8].gap_m, 0.05, 1e-15);
  EXPECT_LT((out[9].point - Eigen::Vector3d(0.45, 0, 0.45)).norm(), 1e-15);  // on the diagonal
  EXPECT_NEAR(found.nearest_cell2, 0.25 * 0.25, 1e-15);
}

TEST(NetContacts, AKnotOutOfReachTakesNothingOfItsOwn) {
  // Near knot 1 only: its two strings are tested, the cells with it as a
  // corner too; knot 2, far, gives no record and no string or cell of its
  // own (2-3 and 0-2 have no end near).
  const Model m = square({1.1, 0.1, -0.1}, {0, 0, 0}, 0.1);
  const State s = with_all_balls(m);
  NearKnots near;
  std::vector<ContactRecord> out;
  const NetSearch found = ball_net_records(m, s, 0, 0.5, near, out);
  EXPECT_EQ(found.near, 1u);
  EXPECT_EQ(found.tested, 3);  // strings 0-1 and 1-3, cell 0-1-3
  for (const ContactRecord& r : out)
    for (int k = 0; k < r.n; ++k) EXPECT_NE(r.knot[static_cast<std::size_t>(k)], 2);
  // Its closest point on everything is the corner: knot 1's record only.
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].knot[0], 1);
  // Far from everything: nothing at all.
  out.clear();
  const Model far = square({3, 3, 3}, {0, 0, 0}, 0.1);
  EXPECT_EQ(ball_net_records(far, with_all_balls(far), 0, 0.5, near, out).near, 0u);
  EXPECT_TRUE(out.empty());
}

TEST(NetContacts, ReversedOrderReversesEachKindInTurn) {
  const Model m = square({0.7, 0.25, 0.2}, {0, -2, 0}, 0.2);
  const State s = with_all_balls(m);
  NearKnots near;
  std::vector<ContactRecord> forward, backward;
  visit_net_features(m, s, 0, 10.0, false, near, [&](const ContactRecord& r) { forward.push_back(r); });
  visit_net_features(m, s, 0, 10.0, true, near, [&](const ContactRecord& r) { backward.push_back(r); });
  ASSERT_EQ(forward.size(), backward.size());
  // Knots, then strings, then cells, each group's order turned round.
  for (int n = 1; n <= 3; ++n) {
    std::vector<std::array<std::int32_t, 3>> a, b;
    for (const ContactRecord& r : forward)
      if (r.n == n) a.push_back(r.knot);
    for (const ContactRecord& r : backward)
      if (r.n == n) b.push_back(r.knot);
    std::reverse(b.begin(), b.end());
    EXPECT_EQ(a, b) << n;
  }
  for (std::size_t q = 1; q < backward.size(); ++q) EXPECT_LE(backward[q - 1].n, backward[q].n);
}

TEST(NetContacts, ARecordIsMadeFromTheStateAsItIsWhenReached) {
  // A visitor that moves knot 1 up by 0.1 m when it meets knot 0's record:
  // the later string 0-1's point is on the string where it is now.
  const Model m = square({0.7, 0.25, 0.2}, {0, -2, 0}, 0.2);
  State s = with_all_balls(m);
  NearKnots near;
  std::vector<ContactRecord> seen;
  visit_net_features(m, s, 0, 10.0, false, near, [&](const ContactRecord& r) {
    if (r.n == 1 && r.knot[0] == 0) s.x(1, 1) += 0.1;
    seen.push_back(r);
  });
  const auto it = std::find_if(seen.begin(), seen.end(),
                               [](const ContactRecord& r) { return r.n == 2 && r.knot[0] == 0 && r.knot[1] == 1; });
  ASSERT_NE(it, seen.end());
  EXPECT_GT(it->point.y(), 0.0);
  EXPECT_LT((it->point - point_of(s, *it)).norm(), 1e-15);
}

TEST(NetContacts, TheSolvesKeepWhatTheStepCanReachAndActivateWhatTouches) {
  // A ball 0.05 m above the cell, falling at 2.5 m/s: within what a 1/60 s
  // step closes (0.042 m) and the tolerance (0.01 m), so kept; neither
  // touching nor closing within the step, so not active.
  const double h = 1.0 / 60.0;
  Model m = square({0.7, 0.25, 0.2}, {0, -2.5, 0}, 0.2);
  m.epsilon_m = 0.01;
  const State s = with_all_balls(m);
  const Eigen::Matrix3Xd v_pred = s.v, bv_pred = s.bv;
  std::vector<ContactRecord> kept;
  find_net_contacts(m, s, v_pred, bv_pred, h, longest_net_edge(m), kept);
  const auto below = std::find_if(kept.begin(), kept.end(), [](const ContactRecord& r) { return r.n == 3; });
  ASSERT_NE(below, kept.end());
  EXPECT_NEAR(below->gap_m, 0.05, 1e-15);
  EXPECT_FALSE(below->active);
  for (const ContactRecord& r : kept) EXPECT_LT(r.gap_m, m.epsilon_m + h * std::max(0.0, r.approach_m_s));
  // Faster (4 m/s: 0.067 m a step): the same cell is closing within the step.
  Model fast = square({0.7, 0.25, 0.2}, {0, -4, 0}, 0.2);
  const State sf = with_all_balls(fast);
  find_net_contacts(fast, sf, sf.v, sf.bv, h, longest_net_edge(fast), kept);
  const auto hit = std::find_if(kept.begin(), kept.end(), [](const ContactRecord& r) { return r.n == 3; });
  ASSERT_NE(hit, kept.end());
  EXPECT_TRUE(hit->active);
  // In the tolerance band (0.005 m above, epsilon 0.01 m) and still: kept,
  // but not on, since its row's target (the gap closed within the step)
  // would pull the ball down at 0.3 m/s.
  Model band = square({0.7, 0.205, 0.2}, {0, 0, 0}, 0.2);
  const State sb = with_all_balls(band);
  find_net_contacts(band, sb, sb.v, sb.bv, h, longest_net_edge(band), kept);
  const auto in_band = std::find_if(kept.begin(), kept.end(), [](const ContactRecord& r) { return r.n == 3; });
  ASSERT_NE(in_band, kept.end());
  EXPECT_NEAR(in_band->gap_m, 0.005, 1e-15);
  EXPECT_FALSE(in_band->active);
  // Sunk in: on.
  Model sunk = square({0.7, 0.19, 0.2}, {0, 0, 0}, 0.2);
  const State ss = with_all_balls(sunk);
  find_net_contacts(sunk, ss, ss.v, ss.bv, h, longest_net_edge(sunk), kept);
  const auto under = std::find_if(kept.begin(), kept.end(), [](const ContactRecord& r) { return r.n == 3; });
  ASSERT_NE(under, kept.end());
  EXPECT_TRUE(under->active);
  // Parting: nothing but what touches.
  Model up = square({0.7, 0.25, 0.2}, {0, 4, 0}, 0.2);
  const State su = with_all_balls(up);
  find_net_contacts(up, su, su.v, su.bv, h, longest_net_edge(up), kept);
  EXPECT_TRUE(kept.empty());
}

}  // namespace
}  // namespace swish
