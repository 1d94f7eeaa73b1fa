// Balls against each other, against momentum and energy conservation.

#include <gtest/gtest.h>

#include <cmath>

#include "engine/energy.hpp"
#include "engine/simulation.hpp"
#include "tests/engine/contacts/contact_test_support.hpp"
#include "tests/engine/test_models.hpp"

namespace swish {
namespace {

using test::ball_at;
using test::with_all_balls;

TEST(BallBall, ElasticExchangeConservesMomentumAndEnergy) {
  // Oblique hit of unequal balls, restitution 1, no gravity.
  Model m = test::balls_only(
      {ball_at({0, 0, 0}, {2, 0.5, 0}, 0.3, 1.0), ball_at({0.6, 0.1, 0}, {-1, 0, 0.2}, 0.3, 2.5)}, {Effect::kBallBall});
  m.ball_restitution = 1.0;
  m.rest_speed_m_s = 0.0;
  State s = with_all_balls(m);
  const Eigen::Vector3d p0 = 1.0 * s.bv.col(0) + 2.5 * s.bv.col(1);
  const double e0 = energy(m, s).total();
  CollisionBuffers buf;
  Profile prof;
  respond_to_collisions(m, s, buf, prof);
  ASSERT_EQ(prof.contacts, 1);
  const Eigen::Vector3d p1 = 1.0 * s.bv.col(0) + 2.5 * s.bv.col(1);
  EXPECT_NEAR((p1 - p0).norm(), 0.0, 1e-12);
  EXPECT_NEAR(energy(m, s).total(), e0, 1e-12);
  // The normal components were exchanged as a 1-D collision, so now they separate.
  const Eigen::Vector3d n = (s.bx.col(0) - s.bx.col(1)).normalized();
  EXPECT_GT((s.bv.col(0) - s.bv.col(1)).dot(n), 0.0);
}

TEST(BallBall, EqualMassesHeadOnSwapVelocities) {
  Model m = test::balls_only({ball_at({0, 0, 0}, {3, 0, 0}), ball_at({0.605, 0, 0}, {0, 0, 0})}, {Effect::kBallBall});
  m.ball_restitution = 1.0;
  State s = with_all_balls(m);
  CollisionBuffers buf;
  Profile prof;
  respond_to_collisions(m, s, buf, prof);
  EXPECT_NEAR(s.bv(0, 0), 0.0, 1e-12);
  EXPECT_NEAR(s.bv(0, 1), 3.0, 1e-12);
}

TEST(BallBall, SeparatingBallsAreLeftAlone) {
  Model m = test::balls_only({ball_at({0, 0, 0}, {-1, 0, 0}), ball_at({0.6, 0, 0}, {1, 0, 0})}, {Effect::kBallBall});
  State s = with_all_balls(m);
  CollisionBuffers buf;
  Profile prof;
  respond_to_collisions(m, s, buf, prof);
  EXPECT_EQ(prof.contacts, 0);
  EXPECT_EQ(s.bv(0, 0), -1.0);
}

}  // namespace
}  // namespace swish
