// Balls against the net at the step's end: impulses by weight, and a ball
// smaller than the mesh that must not slip through it.

#include <gtest/gtest.h>

#include <cmath>

#include "engine/energy.hpp"
#include "engine/simulation.hpp"
#include "tests/engine/contacts/contact_test_support.hpp"
#include "tests/engine/test_models.hpp"

namespace swish {
namespace {

using test::ball_at;
using test::shoot_through_mesh;
using test::with_all_balls;

TEST(BallNet, StringImpulseGoesToBothEndsByWeight) {
  // A ball falling on the middle of a free string, 1/4 along it.
  Eigen::Matrix3Xd x(3, 2);
  x << 0.0, 1.0, 0.0, 0.0, 0.0, 0.0;
  Model m = test::particles(x, 0.5, {Effect::kBallNet});
  m.springs[0].i = {0};
  m.springs[0].j = {1};
  m.springs[0].rest_m = {1.0};
  m.finalize();
  m.throws = {ball_at({0.25, 0.305, 0}, {0, -2, 0}, 0.3, 1.0)};
  m.ball_restitution = 0.0;
  State s = with_all_balls(m);
  CollisionBuffers buf;
  Profile prof;
  respond_to_collisions(m, s, buf, prof);
  ASSERT_EQ(prof.contacts, 1);
  // Momentum is conserved and the ends get (1-t) : t = 3 : 1 of the impulse.
  const double p = 1.0 * s.bv(1, 0) + 0.5 * (s.v(1, 0) + s.v(1, 1));
  EXPECT_NEAR(p, -2.0, 1e-12);
  EXPECT_NEAR(s.v(1, 0) / s.v(1, 1), 3.0, 1e-12);
  // Perfectly inelastic: the ball and the string point now move together.
  EXPECT_NEAR(s.bv(1, 0), 0.75 * s.v(1, 0) + 0.25 * s.v(1, 1), 1e-12);
}

// A 10 x 10 flat net of spacing 0.22 m pinned at its border, and a ball of
// radius 0.05 m (smaller than the mesh) shot down at it at `speed`: at the
// middle of a cell, of a string, and at a knot. It must stay on its side.

TEST(BallNet, SmallFastBallDoesNotSlipThroughTheMesh) { shoot_through_mesh(20.0); }

}  // namespace
}  // namespace swish
