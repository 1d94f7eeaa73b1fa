// The derivative against forces worked out by hand: gravity alone, one
// stretched spring, one damper, a ball's spin; nothing where no effect is
// named; equal and opposite forces on a free spring's ends.

#include "engine/derivative.hpp"

#include <gtest/gtest.h>

#include "engine/profile.hpp"
#include "tests/engine/test_models.hpp"

namespace swish {
namespace {

Rate rate_of(const Model& m, const State& s) {
  Rate r;
  ForceBuffers buf;
  Profile profile;
  evaluate(m, s, r, buf, profile);
  return r;
}

TEST(Derivative, GravityAloneAcceleratesFreeKnotsAndNotPinnedOnes) {
  Eigen::Matrix3Xd x(3, 2);
  x << 0, 1, 2, 3, 4, 5;
  Model m = test::particles(x, 0.3, {Effect::kGravity});
  m.gravity_m_s2 = {0.5, -9.0, 0.25};
  m.pinned[1] = 1;
  m.finalize();
  State s = initial_state(m);
  s.v.col(0) = Eigen::Vector3d(1, 2, 3);
  const Rate r = rate_of(m, s);
  EXPECT_EQ(r.x.col(0), s.v.col(0));
  EXPECT_EQ(r.v.col(0), m.gravity_m_s2);
  EXPECT_EQ(r.v.col(1), Eigen::Vector3d::Zero());
}

TEST(Derivative, NoEffectNamedNoAcceleration) {
  Model m = test::one_spring(2.0, 100.0, 5.0, 1.0, 0.3);
  m.set_effects({});
  State s = initial_state(m);
  s.v.col(1) = Eigen::Vector3d(0.5, 0, 0);
  const Rate r = rate_of(m, s);
  EXPECT_EQ(r.v.cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(r.x, s.v);
}

// A knot of mass m at L + d on a spring to a pinned anchor: a = -k d / m
// along the spring; moving outward at u with a damper c: a = -(k d + c u) / m.
TEST(Derivative, ASpringAndADamperPullAlongTheString) {
  const double mass = 2.0, k = 150.0, c = 4.0, rest = 0.8, d = 0.05, u = 0.7;
  Model m = test::one_spring(mass, k, c, rest, d);
  State s = initial_state(m);
  s.v.col(1) = Eigen::Vector3d(u, 0, 0);
  Rate r = rate_of(m, s);
  EXPECT_NEAR(r.v(0, 1), -(k * d + c * u) / mass, 1e-12);
  EXPECT_EQ(r.v(1, 1), 0.0);
  EXPECT_EQ(r.v(2, 1), 0.0);
  EXPECT_EQ(r.v.col(0), Eigen::Vector3d::Zero());  // the anchor is pinned
  // Sideways motion stretches nothing to first order: the damper sees no
  // speed along the string.
  s.v.col(1) = Eigen::Vector3d(0, u, 0);
  r = rate_of(m, s);
  EXPECT_NEAR(r.v(0, 1), -k * d / mass, 1e-12);
  EXPECT_NEAR(r.v(1, 1), 0.0, 1e-12);
}

TEST(Derivative, AFreeSpringsEndsFeelEqualAndOppositeForces) {
  Model m = test::one_spring(1.5, 80.0, 3.0, 1.0, 0.2);
  m.pinned[0] = 0;
  m.finalize();
  State s = initial_state(m);
  s.x.col(1) = Eigen::Vector3d(0.6, 0.7, -0.4);
  s.v.col(0) = Eigen::Vector3d(0.1, -0.3, 0.2);
  ForceBuffers buf;
  Profile profile;
  accumulate_forces(m, s, buf, profile);
  EXPECT_LT((buf.f.col(0) + buf.f.col(1)).norm(), 1e-12);
  EXPECT_GT(buf.f.col(0).norm(), 1.0);
  // Along the string.
  const Eigen::Vector3d axis = (s.x.col(1) - s.x.col(0)).normalized();
  EXPECT_LT(buf.f.col(0).cross(axis).norm(), 1e-12);
}

// A spinning ball in free fall: its centre falls at g, its spin stays, and
// its orientation turns at dq/dt = 1/2 (0, w) q.
TEST(Derivative, ABallFallsAndItsOrientationTurnsWithItsSpin) {
  Throw t;
  t.position_m = {0, 3, 0};
  t.velocity_m_s = {1, 0, 0};
  t.spin_rad_s = {0, 0, 4};
  Model m = test::balls_only({t}, {Effect::kGravity});
  State s = initial_state(m);
  spawn_ball(m, s);
  const Rate r = rate_of(m, s);
  EXPECT_EQ(r.bx.col(0), t.velocity_m_s);
  EXPECT_EQ(r.bv.col(0), m.gravity_m_s2);
  EXPECT_EQ(r.bw.col(0), Eigen::Vector3d::Zero());
  // q = 1: dq/dt = (0, w / 2).
  EXPECT_EQ(r.bq.col(0), Eigen::Vector4d(0, 0, 0, 2));
}

}  // namespace
}  // namespace swish
