// The quantities through contact against closed forms: a ball dropped on the
// ground (its first contact's time and place, the energy its bounce loses),
// a falling knot's sag, and the study's orders and reference on a
// scene whose trajectory error does not converge but whose quantities do.

#include "tools/accuracy/contact_measures.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "engine/energy.hpp"
#include "engine/simulation.hpp"
#include "tests/engine/test_models.hpp"
#include "tools/accuracy/accuracy_study.hpp"

namespace swish::accuracy {
namespace {

// A ball of radius r dropped from rest with its bottom at height d over the
// ground: it touches at t = sqrt(2 d / g), where its speed is g t.
Model dropped_ball(double d, double r, Integrator integrator, double dt) {
  Throw t;
  t.position_m = Eigen::Vector3d(0.3, r + d, -0.2);
  t.radius_m = r;
  t.mass_kg = 0.6;
  Model m = test::balls_only({t}, {Effect::kGravity, Effect::kBallGround});
  m.ground_y_m = 0.0;
  m.integrator = integrator;
  m.dt_s = dt;
  return m;
}

ContactMeasures follow(const Model& m, double seconds) {
  State s = initial_state(m);
  Simulation sim(m, s);
  ContactFollower follower(m, s);
  const double e0 = energy(m, s).total();
  while (s.t_s < seconds - 0.5 * m.dt_s) {
    sim.step(s);
    follower.observe(s);
  }
  return follower.finish(s, e0, sim.monitor().injected_j(), energy(m, s).total());
}

TEST(ContactMeasures, ADroppedBallsFirstContactIsWhereAndWhenItFalls) {
  const double d = 0.8, r = 0.11, g = 9.8;
  const double t_touch = std::sqrt(2 * d / g), v = g * t_touch;
  for (const Integrator integ : {Integrator::kSymplecticEuler, Integrator::kRK4, Integrator::kImplicitEuler}) {
    for (const double dt : {1e-3, 2.5e-4}) {
      const Model m = dropped_ball(d, r, integ, dt);
      const ContactMeasures c = follow(m, 0.6);
      ASSERT_EQ(c.first_contact_s.size(), 1u);
      // Answered when the ball comes within the contact tolerance, at a step.
      const double early = m.epsilon_m / v;
      EXPECT_GT(c.first_contact_s[0], t_touch - early - 2 * dt) << integrator_name(integ) << " at " << dt;
      EXPECT_LT(c.first_contact_s[0], t_touch + 2 * dt) << integrator_name(integ) << " at " << dt;
      EXPECT_NEAR(c.first_contact_m[0].x(), 0.3, 1e-12);
      EXPECT_NEAR(c.first_contact_m[0].z(), -0.2, 1e-12);
      EXPECT_NEAR(c.first_contact_m[0].y(), r, m.epsilon_m + 2 * v * dt);
      EXPECT_EQ(c.deepest_sag_m, 0.0) << "no knots";
    }
  }
}

TEST(ContactMeasures, TheEnergyLostIsTheBouncesShare) {
  // One bounce at restitution e keeps e^2 of the kinetic energy m g d at
  // impact; the run ends in flight after it, before the second.
  const double d = 0.8, r = 0.11, g = 9.8, mass = 0.6;
  Model m = dropped_ball(d, r, Integrator::kRK4, 1e-4);
  const double e = m.restitution;
  const ContactMeasures c = follow(m, std::sqrt(2 * d / g) * 1.5);
  EXPECT_NEAR(c.energy_lost_j, (1 - e * e) * mass * g * d, 0.02 * mass * g * d);
}

TEST(ContactMeasures, AFallingKnotsSag) {
  Eigen::Matrix3Xd x(3, 2);
  x.col(0) = Eigen::Vector3d(0, 2.0, 0);
  x.col(1) = Eigen::Vector3d(1, 3.0, 0);
  Model m = test::particles(x, 0.1, {Effect::kGravity});
  m.integrator = Integrator::kRK4;  // exact on a parabola
  m.dt_s = 1e-3;
  const ContactMeasures c = follow(m, 0.5);
  EXPECT_NEAR(c.deepest_sag_m, 0.5 * 9.8 * 0.25, 1e-9);
  EXPECT_TRUE(c.first_contact_s.empty());
}

TEST(ContactMeasures, ANeverIsInfinitelyFarFromAContactAndEqualToANever) {
  ContactMeasures touched, never, never_too;
  touched.first_contact_s = {0.4};
  touched.first_contact_m = {Eigen::Vector3d(0, 1, 0)};
  touched.end_height_m = {0.5};
  never.first_contact_s = never_too.first_contact_s = {std::numeric_limits<double>::quiet_NaN()};
  never.first_contact_m = never_too.first_contact_m = {Eigen::Vector3d::Constant(std::nan(""))};
  never.end_height_m = never_too.end_height_m = {0.5};
  const auto off = touched.errors(never);
  EXPECT_TRUE(std::isinf(off[static_cast<std::size_t>(Quantity::kFirstContactTime)]));
  EXPECT_TRUE(std::isinf(off[static_cast<std::size_t>(Quantity::kFirstContactPlace)]));
  EXPECT_EQ(off[static_cast<std::size_t>(Quantity::kRestHeight)], 0.0);
  const auto same = never.errors(never_too);
  EXPECT_EQ(same[static_cast<std::size_t>(Quantity::kFirstContactTime)], 0.0);
  EXPECT_EQ(same[static_cast<std::size_t>(Quantity::kFirstContactPlace)], 0.0);
}

// Balls bouncing on the ground: the quantities converge whichever
// integrator runs them. The energy the bounces take (an integral over the
// run) at first order or better; a contact's time is answered at a step, so its error
// is within a step or two of the run's own, not smoothly of an order. A
// reference too coarse to judge them is refined until it does.
TEST(ContactMeasures, TheStudyFitsOrdersThroughContactAndRefinesItsReference) {
  Throw a, b;
  a.position_m = Eigen::Vector3d(0, 0.9, 0);
  a.velocity_m_s = Eigen::Vector3d(0.7, 0.5, 0);
  a.radius_m = 0.1;
  b.position_m = Eigen::Vector3d(1, 1.3, 0.4);
  b.radius_m = 0.15;
  b.time_s = 0.05;
  Model m = test::balls_only({a, b}, {Effect::kGravity, Effect::kBallGround});
  m.ground_y_m = 0.0;
  StudySpec spec;
  spec.integrators = {Integrator::kSymplecticEuler, Integrator::kMidpoint, Integrator::kImplicitEuler};
  spec.dts_s = parse_dts("1e-2:1e-4");
  spec.seconds = 0.8;
  spec.repeats = 1;
  spec.reference_dt_s = 2e-3;  // too coarse for runs down to 1e-4
  spec.max_refinements = 6;
  const Study st = run_study(m, spec);
  EXPECT_GT(st.refinements, 0);
  const QuantityCheck& lost = st.quantities[static_cast<std::size_t>(Quantity::kEnergyLost)];
  EXPECT_TRUE(lost.converged) << "check " << lost.check << ", median " << lost.median;
  for (const Integrator integ : spec.integrators) {
    // First order at least (the bounces' timing); measured 1.1 to 1.4.
    const double order = fitted_order(st, integ, Quantity::kEnergyLost);
    EXPECT_GT(order, 0.8) << integrator_name(integ);
    EXPECT_LT(order, 1.7) << integrator_name(integ);
  }
  EXPECT_TRUE(st.quantities[static_cast<std::size_t>(Quantity::kFirstContactTime)].applies);
  for (const accuracy::Run& r : st.runs) {
    EXPECT_LE(r.quantity_error[static_cast<std::size_t>(Quantity::kFirstContactTime)],
              2 * r.dt_s + 2 * st.reference_dt_s)
        << integrator_name(r.integrator) << " at " << r.dt_s;
  }
  EXPECT_FALSE(st.quantities[static_cast<std::size_t>(Quantity::kDeepestSag)].applies) << "no net";
}

}  // namespace
}  // namespace swish::accuracy
