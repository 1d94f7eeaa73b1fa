// Balls on the ground, against closed forms: resting, coming to rest,
// Coulomb's sliding distance, rolling at five sevenths.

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

Model ground_scene(Eigen::Vector3d x, Eigen::Vector3d v, bool spin) {
  std::vector<Effect> fx{Effect::kGravity, Effect::kBallGround};
  if (spin) fx.push_back(Effect::kBallSpin);
  Model m = test::balls_only({ball_at(x, v)}, fx);
  m.ground_y_m = 0.0;
  m.integrator = Integrator::kSymplecticEuler;
  return m;
}

TEST(BallGround, RestingBallNeitherSinksNorJittersFor10Seconds) {
  for (Integrator integ : test::all_integrators()) {
    Model m = ground_scene({0, 0.3, 0}, {0, 0, 0}, true);
    m.integrator = integ;
    State s = initial_state(m);
    Simulation sim(m, s);
    double lo = 1e9, hi = -1e9, vmax = 0.0;
    for (int k = 0; k < 10000; ++k) {
      sim.step(s);
      lo = std::min(lo, s.bx(1, 0));
      hi = std::max(hi, s.bx(1, 0));
      vmax = std::max(vmax, s.bv.col(0).norm());
    }
    EXPECT_GT(lo, 0.3 - m.epsilon_m) << integrator_name(integ);
    EXPECT_LT(hi - lo, 1e-9) << integrator_name(integ) << ": jitter";
    EXPECT_LT(vmax, 1e-9) << integrator_name(integ);
  }
}

TEST(BallGround, DroppedBallComesToRestOnTheGround) {
  Model m = ground_scene({0, 2.0, 0}, {0, 0, 0}, false);
  State s = initial_state(m);
  Simulation sim(m, s);
  sim.run_until(s, 5.0);
  EXPECT_NEAR(s.bx(1, 0), 0.3, m.epsilon_m);
  EXPECT_LT(s.bv.col(0).norm(), 1e-9);
}

TEST(BallGround, FrictionStopsASlidingBallWhereCoulombSays) {
  // Without spin: decelerates at mu g, stops after v0^2 / (2 mu g).
  const double v0 = 2.0, mu = 0.3, g = 9.8;
  Model m = ground_scene({0, 0.3, 0}, {v0, 0, 0}, false);
  m.ball_friction = mu;
  State s = initial_state(m);
  Simulation sim(m, s);
  sim.run_until(s, 0.5 * v0 / (mu * g));
  EXPECT_NEAR(s.bv(0, 0), 0.5 * v0, 0.01);  // half speed at half the stopping time
  sim.run_until(s, 2.0);
  EXPECT_LT(std::abs(s.bv(0, 0)), 1e-3);
  EXPECT_NEAR(s.bx(0, 0), v0 * v0 / (2 * mu * g), 0.01);
}

TEST(BallGround, WithSpinFrictionMakesItRollAtFiveSevenths) {
  // A sliding ball's friction spins it up until it rolls, at 5/7 of its speed.
  const double v0 = 2.0;
  Model m = ground_scene({0, 0.3, 0}, {v0, 0, 0}, true);
  State s = initial_state(m);
  Simulation sim(m, s);
  sim.run_until(s, 2.0);
  EXPECT_NEAR(s.bv(0, 0), 5.0 / 7.0 * v0, 0.01);
  // Rolling: the contact point is at rest, w = v / r about -z.
  EXPECT_NEAR(s.bw(2, 0), -s.bv(0, 0) / 0.3, 0.05);
  // The orientation turned about -z.
  EXPECT_GT(std::abs(s.bq(3, 0)), 0.1);
}

TEST(BallGround, RollingResistanceSlowsARollingBallAtFiveSeventhsCG) {
  // Rolling without slipping, torque c r N against the spin: a = 5/7 c g.
  const double v0 = 2.0, c = 0.05, g = 9.8;
  Model m = ground_scene({0, 0.3, 0}, {v0, 0, 0}, true);
  m.ground_rolling_resistance = c;
  State s = initial_state(m);
  Simulation sim(m, s);
  sim.step(s);
  s.bw.col(0) = Eigen::Vector3d(0, 0, -s.bv(0, 0) / 0.3);  // start rolling, not sliding
  const double t0 = s.t_s, u0 = s.bv(0, 0);
  sim.run_until(s, t0 + 1.0);
  EXPECT_NEAR(s.bv(0, 0), u0 - 5.0 / 7.0 * c * g * 1.0, 0.01);
  // And it comes to rest, after about v0 / (5/7 c g) = 5.7 s.
  sim.run_until(s, 8.0);
  EXPECT_LT(std::abs(s.bv(0, 0)), 0.01);
}

}  // namespace
}  // namespace swish
