// Continuous detection: a ball fast enough to jump past the net or a bar in
// one step is caught on its way.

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

using test::shoot_through_mesh;

// At 300 m/s the ball moves 0.3 m a step, three of its diameters and more
// than a cell: the end-of-step tests alone miss the net (without the swept
// test every one of these goes through); continuous detection catches it.
TEST(BallNet, BulletFastBallIsCaughtBySweptTests) { shoot_through_mesh(300.0); }

// A ball of radius 0.05 m at 300 m/s against a bar (capsule) of radius
// 0.05 m: a step jumps 0.3 m, from 0.25 m before the bar to 0.05 m past its
// axis, where the end-of-step test alone would push it out beyond the bar.

// A ball of radius 0.05 m at 300 m/s against a bar (capsule) of radius
// 0.05 m: a step jumps 0.3 m, from 0.25 m before the bar to 0.05 m past its
// axis, where the end-of-step test alone would push it out beyond the bar.
TEST(BallFrame, BulletFastBallBouncesOffABar) {
  Model m = test::balls_only({ball_at({-0.55, 0, 0}, {300, 0, 0}, 0.05, 0.5)}, {Effect::kBallFrame});
  m.capsules = {{Eigen::Vector3d(0, 0, -1), Eigen::Vector3d(0, 0, 1), 0.05}};
  m.monitor.enabled = false;
  State s = initial_state(m);
  Simulation sim(m, s);
  for (int k = 0; k < 10; ++k) sim.step(s);
  EXPECT_LT(s.bx(0, 0), -0.1) << "the ball passed the bar";
  EXPECT_LT(s.bv(0, 0), 0.0) << "the ball did not bounce back";
}

}  // namespace
}  // namespace swish
