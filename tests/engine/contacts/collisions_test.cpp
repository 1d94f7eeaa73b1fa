// Collision effects against what conservation laws and closed forms say.

#include "engine/contacts/collisions.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/energy.hpp"
#include "engine/net_builder.hpp"
#include "engine/simulation.hpp"
#include "tests/engine/test_models.hpp"

namespace swish {
namespace {

Throw ball_at(Eigen::Vector3d x, Eigen::Vector3d v, double r = 0.3, double mass = 1.0) {
  Throw t;
  t.position_m = x;
  t.velocity_m_s = v;
  t.radius_m = r;
  t.mass_kg = mass;
  return t;
}

State with_all_balls(const Model& m) {
  State s = initial_state(m);
  while (static_cast<std::size_t>(s.n_balls()) < m.throws.size()) spawn_ball(m, s);
  return s;
}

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
void shoot_through_mesh(double speed) {
  const Eigen::Vector3d aims[] = {{0.0, 1.5, 0.0}, {0.0, 1.5, 0.11}, {0.11, 1.5, 0.11}, {0.05, 1.5, -0.03}};
  for (Integrator integ : test::all_integrators())
    for (const Eigen::Vector3d& aim : aims) {
      NetSpec spec;
      spec.shape = NetShape::kFlat;
      spec.origin_m = {0, 1, 0};
      spec.size_m = {1.98, 0, 1.98};
      spec.points = {10, 1, 10};
      spec.pins = {"border"};
      spec.springs[0] = {true, 2500.0, 50.0};
      spec.springs[1] = {true, 1000.0, 20.0};
      spec.springs[2] = {true, 500.0, 10.0};
      NetGeometry g = build_net(spec);
      Model m;
      m.rest_position_m = g.x;
      m.mass_kg = g.mass_kg;
      m.pinned = g.pinned;
      m.springs = g.springs;
      m.cells = g.cells;
      m.finalize();
      m.set_effects({Effect::kGravity, Effect::kSprings, Effect::kDampers, Effect::kBallNet});
      m.integrator = integ;
      m.throws = {ball_at(aim, {0, -speed, 0}, 0.05, 0.5)};
      State s = initial_state(m);
      Simulation sim(m, s);
      double lowest_gap = 1e9;
      for (int k = 0; k < 1000; ++k) {
        sim.step(s);
        // Through the net, the ball would fall below its lowest knot.
        lowest_gap = std::min(lowest_gap, s.bx(1, 0) - s.x.row(1).minCoeff());
      }
      EXPECT_GT(lowest_gap, 0.0) << integrator_name(integ) << " at " << speed << " m/s aimed at " << aim.transpose()
                                 << ": the ball went through the net";
    }
}

TEST(BallNet, SmallFastBallDoesNotSlipThroughTheMesh) { shoot_through_mesh(20.0); }

// At 300 m/s the ball moves 0.3 m a step, three of its diameters and more
// than a cell: the end-of-step tests alone miss the net (without the swept
// test every one of these goes through); continuous detection catches it.
TEST(BallNet, BulletFastBallIsCaughtBySweptTests) { shoot_through_mesh(300.0); }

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
