// The explicit Runge-Kutta stepper over tableaus (engine/integrators/
// explicit_rk.cpp): the shipped tableaus' stability polynomials, and a
// tableau the project does not ship (Kutta's third-order method) run
// through the same stepper, at its own order, with its own stable step.

#include "engine/integrators/explicit_rk.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/derivative.hpp"
#include "engine/stable_step.hpp"
#include "tests/engine/test_models.hpp"

namespace swish {
namespace {

// Kutta's RK3: c = (0, 1/2, 1); b = (1, 4, 1) / 6.
constexpr ButcherTableau kKutta3{3, {{{}, {0.5}, {-1.0, 2.0}}}, {1.0, 4.0, 1.0}, 6.0};

void expect_polynomial(const ButcherTableau& t, const std::vector<double>& expected) {
  const std::vector<double> r = stability_polynomial(t);
  ASSERT_EQ(r.size(), expected.size());
  for (std::size_t k = 0; k < r.size(); ++k) EXPECT_NEAR(r[k], expected[k], 1e-15) << "z^" << k;
}

TEST(ExplicitRk, StabilityPolynomialsAreTheTaylorSeriesOfTheirOrder) {
  expect_polynomial(kExplicitEulerTableau, {1.0, 1.0});
  expect_polynomial(kMidpointTableau, {1.0, 1.0, 0.5});
  expect_polynomial(kRK4Tableau, {1.0, 1.0, 0.5, 1.0 / 6.0, 1.0 / 24.0});
  expect_polynomial(kKutta3, {1.0, 1.0, 0.5, 1.0 / 6.0});
}

// One undamped spring (omega = 10 rad/s) from x0 = 0.1 m: error at t = 1 s
// against A cos(omega t), halving h.
double spring_error(const ButcherTableau& t, double h) {
  const double k = 100.0, mass = 1.0, x0 = 0.1;
  const Model m = test::one_spring(mass, k, 0.0, 1.0, x0);
  State s = initial_state(m);
  RkBuffers buf;
  Profile prof;
  const int n = static_cast<int>(std::lround(1.0 / h));
  for (int i = 0; i < n; ++i) explicit_rk(t, m, s, h, buf, prof);
  EXPECT_EQ(prof.derivative_evaluations, static_cast<std::int64_t>(n) * t.stages);
  return std::abs(s.x(0, 1) - (1.0 + x0 * std::cos(10.0 * 1.0)));
}

TEST(ExplicitRk, EachTableauConvergesAtItsOrder) {
  const std::vector<std::pair<const ButcherTableau*, double>> cases = {
      {&kExplicitEulerTableau, 1.0}, {&kMidpointTableau, 2.0}, {&kKutta3, 3.0}, {&kRK4Tableau, 4.0}};
  for (const auto& [t, order] : cases) {
    const double h = order == 1.0 ? 1e-4 : 2e-3;
    const double measured = std::log2(spring_error(*t, h) / spring_error(*t, h / 2.0));
    EXPECT_NEAR(measured, order, 0.15) << t->stages << " stages";
  }
}

TEST(ExplicitRk, RK4TableauIsTheClassicalMethodBitForBit) {
  // The tableau stepper against RK4 written out by hand.
  const Model m = test::one_spring(0.3, 2500.0, 5.0, 0.25, 0.04);
  State a = initial_state(m), b = initial_state(m);
  RkBuffers buf;
  Profile prof;
  const double h = 1e-3;
  for (int i = 0; i < 200; ++i) {
    explicit_rk(kRK4Tableau, m, a, h, buf, prof);
    Rate k1, k2, k3, k4;
    State st;
    ForceBuffers f;
    evaluate(m, b, k1, f, prof);
    add_scaled(st, b, 0.5 * h, k1);
    evaluate(m, st, k2, f, prof);
    add_scaled(st, b, 0.5 * h, k2);
    evaluate(m, st, k3, f, prof);
    add_scaled(st, b, h, k3);
    evaluate(m, st, k4, f, prof);
    b.x += (h / 6.0) * (k1.x + 2.0 * k2.x + 2.0 * k3.x + k4.x);
    b.v += (h / 6.0) * (k1.v + 2.0 * k2.v + 2.0 * k3.v + k4.v);
  }
  EXPECT_EQ(state_hash(a), state_hash(b));
}

// The stable step from the tableau alone: on an undamped mode, RK3 holds to
// h omega = sqrt(3) and RK4 to 2 sqrt(2); explicit Euler and midpoint at no
// step; with damping g alone, explicit Euler holds to h g = 2.
TEST(ExplicitRk, StableStepComesFromTheTableau) {
  const double w2 = 1e4;  // omega 100 rad/s
  auto holds = [&](const ButcherTableau& t, double h_omega) {
    return rk_mode_stable(stability_polynomial(t), h_omega / 100.0, w2, 0.0);
  };
  EXPECT_TRUE(holds(kKutta3, 0.99 * std::sqrt(3.0)));
  EXPECT_FALSE(holds(kKutta3, 1.01 * std::sqrt(3.0)));
  EXPECT_TRUE(holds(kRK4Tableau, 0.99 * 2.0 * std::sqrt(2.0)));
  EXPECT_FALSE(holds(kRK4Tableau, 1.01 * 2.0 * std::sqrt(2.0)));
  EXPECT_FALSE(holds(kExplicitEulerTableau, 1e-3));
  EXPECT_FALSE(holds(kMidpointTableau, 1e-3));
  const std::vector<double> euler = stability_polynomial(kExplicitEulerTableau);
  EXPECT_TRUE(rk_mode_stable(euler, 0.99 * 2.0 / 50.0, 0.0, 50.0));
  EXPECT_FALSE(rk_mode_stable(euler, 1.01 * 2.0 / 50.0, 0.0, 50.0));
}

}  // namespace
}  // namespace swish
