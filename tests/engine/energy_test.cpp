// Energies against their closed forms: 1/2 m v^2 and 1/2 I w^2 (I = 2/5 m
// r^2), m g h above the ground, 1/2 k (l - L)^2; nothing stored by an
// effect the scene does not name; the wind's power c w . v.

#include "engine/energy.hpp"

#include <gtest/gtest.h>

#include "tests/engine/test_models.hpp"

namespace swish {
namespace {

TEST(Energy, KineticHeightAndSpringAsTheirClosedForms) {
  const double mass = 0.5, k = 200.0, rest = 1.0, d = 0.1, v = 3.0;
  Model m = test::one_spring(mass, k, 0.0, rest, d);
  m.set_effects({Effect::kGravity, Effect::kSprings});
  m.ground_y_m = -2.0;
  State s = initial_state(m);
  s.v.col(1) = Eigen::Vector3d(0, v, 0);
  s.v.col(0) = Eigen::Vector3d(9, 9, 9);  // pinned: not counted
  const Energy e = energy(m, s);
  EXPECT_NEAR(e.kinetic_j, 0.5 * mass * v * v, 1e-12);
  EXPECT_NEAR(e.gravitational_j, mass * 9.8 * 2.0, 1e-12);  // the free knot at y 0, 2 m above the ground
  EXPECT_NEAR(e.spring_j, 0.5 * k * d * d, 1e-12);
  EXPECT_NEAR(spring_energy(m, s), 0.5 * k * d * d, 1e-12);
  EXPECT_NEAR(e.total(), e.kinetic_j + e.gravitational_j + e.spring_j, 1e-12);
}

TEST(Energy, AnEffectNotNamedStoresNothing) {
  Model m = test::one_spring(0.5, 200.0, 0.0, 1.0, 0.1);
  m.set_effects({});
  const State s = initial_state(m);
  const Energy e = energy(m, s);
  EXPECT_EQ(e.gravitational_j, 0.0);
  EXPECT_EQ(e.spring_j, 0.0);
  EXPECT_EQ(spring_energy(m, s), 0.0);
}

TEST(Energy, ABallsTranslationSpinAndHeight) {
  Throw t;
  t.position_m = {0, 4, 0};
  t.velocity_m_s = {3, 0, 4};
  t.spin_rad_s = {0, 10, 0};
  t.mass_kg = 0.6;
  t.radius_m = 0.12;
  Model m = test::balls_only({t}, {Effect::kGravity});
  m.ground_y_m = -1.0;
  State s = initial_state(m);
  spawn_ball(m, s);
  const double inertia = 0.4 * 0.6 * 0.12 * 0.12;
  const double kinetic = 0.5 * 0.6 * 25.0 + 0.5 * inertia * 100.0, height = 0.6 * 9.8 * 5.0;
  EXPECT_NEAR(energy(m, s).kinetic_j, kinetic, 1e-12);
  EXPECT_NEAR(energy(m, s).gravitational_j, height, 1e-12);
  EXPECT_NEAR(ball_energy(m, s, 0), kinetic + height, 1e-12);
}

TEST(Energy, OnlyTheWindPutsPowerIn) {
  Eigen::Matrix3Xd x = Eigen::Matrix3Xd::Zero(3, 2);
  Model calm = test::particles(x, 1.0, {Effect::kGravity, Effect::kAirDrag});
  EXPECT_FALSE(has_power_in(calm));
  Model windy = test::particles(x, 1.0, {Effect::kGravity, Effect::kWind});
  windy.wind_m_s = {2, 0, 1};
  windy.wind_drag_n_s_m = 0.3;
  ASSERT_TRUE(has_power_in(windy));
  State s = initial_state(windy);
  s.v.col(0) = Eigen::Vector3d(1, 5, 0);
  s.v.col(1) = Eigen::Vector3d(0.5, 0, -2);
  // c w . (v0 + v1) = 0.3 * (2 * 1.5 + 1 * -2).
  EXPECT_NEAR(power_in(windy, s), 0.3 * (2 * 1.5 - 2.0), 1e-12);
}

}  // namespace
}  // namespace swish
