// Integrators against closed forms: free fall, a spring's period, a damped
// spring's decay, convergence orders and energy behaviour.

#include "engine/integrators/integrators.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/energy.hpp"
#include "tests/engine/test_models.hpp"

namespace swish {
namespace {

class EachIntegrator : public ::testing::TestWithParam<Integrator> {};

std::string name_of(const ::testing::TestParamInfo<Integrator>& info) { return integrator_name(info.param); }

// Integrates the model's ODE alone (no collisions, no monitor) for n steps of h.
State run(const Model& m, State s, double h, int n) {
  IntegratorBuffers buf;
  Profile prof;
  for (int k = 0; k < n; ++k) {
    integrate(m.integrator, m, s, h, buf, prof);
    s.t_s += h;
  }
  return s;
}

// Free fall from (0, 10, 0) at (3, 4, 0) m/s for 1 s at h = 1 ms. The exact
// parabola is y = 10 + 4 t - g t^2 / 2. The discrete solutions are known in
// closed form too: explicit Euler lags by g T h / 2, symplectic and implicit
// Euler (and local-global, implicit Euler too) lead by g T h / 2, midpoint and RK4 are exact for a quadratic.
TEST_P(EachIntegrator, FreeFallFollowsTheParabola) {
  Eigen::Matrix3Xd x(3, 1);
  x << 0.0, 10.0, 0.0;
  Model m = test::particles(x, 0.5, {Effect::kGravity});
  m.integrator = GetParam();
  State s = initial_state(m);
  s.v.col(0) = Eigen::Vector3d(3.0, 4.0, 0.0);
  const double h = 1e-3, T = 1.0, g = 9.8;
  s = run(m, s, h, 1000);
  const double exact_y = 10.0 + 4.0 * T - 0.5 * g * T * T;
  double offset = 0.0;
  switch (GetParam()) {
    case Integrator::kExplicitEuler:
      offset = 0.5 * g * T * h;
      break;
    case Integrator::kSymplecticEuler:
    case Integrator::kImplicitEuler:
    case Integrator::kLocalGlobal:
      offset = -0.5 * g * T * h;
      break;
    default:
      break;
  }
  EXPECT_NEAR(s.x(1, 0), exact_y + offset, 1e-9);
  EXPECT_NEAR(s.x(0, 0), 3.0 * T, 1e-9);
  EXPECT_NEAR(s.v(1, 0), 4.0 - g * T, 1e-9);
}

// A ball in free fall too (the balls share the integrator with the net).
TEST_P(EachIntegrator, BallFreeFallFollowsTheParabola) {
  Throw t;
  t.position_m = {0.0, 10.0, 0.0};
  t.velocity_m_s = {1.0, 0.0, 0.0};
  Model m = test::balls_only({t}, {Effect::kGravity});
  m.integrator = GetParam();
  State s = initial_state(m);
  spawn_ball(m, s);
  s = run(m, s, 1e-3, 500);
  const double T = 0.5, g = 9.8;
  const double tol =
      (GetParam() == Integrator::kMidpoint || GetParam() == Integrator::kRK4) ? 1e-9 : 0.5 * g * T * 1e-3 + 1e-9;
  EXPECT_NEAR(s.bx(1, 0), 10.0 - 0.5 * g * T * T, tol);
  EXPECT_NEAR(s.bx(0, 0), T, 1e-9);
}

// Error at t = 1 s of a damped spring, m x'' = -k x - c x', against
//   x(t) = e^{-zeta w t} (x0 cos(wd t) + zeta w x0 / wd sin(wd t)).
double damped_spring_error(Integrator integ, double h, double c = 0.4) {
  const double mass = 1.0, k = 40.0, x0 = 0.1, L = 1.0;
  Model m = test::one_spring(mass, k, c, L, x0);
  m.integrator = integ;
  const int n = static_cast<int>(std::lround(1.0 / h));
  const State s = run(m, initial_state(m), h, n);
  const double w = std::sqrt(k / mass), zeta = c / (2.0 * std::sqrt(k * mass)), wd = w * std::sqrt(1.0 - zeta * zeta);
  const double t = n * h;
  const double exact = std::exp(-zeta * w * t) * (x0 * std::cos(wd * t) + zeta * w * x0 / wd * std::sin(wd * t));
  return std::abs(s.x(0, 1) - L - exact);
}

TEST(Integrators, DampedSpringDecaysAsTheAnalyticSolution) {
  // RK4 at a fine step reproduces the closed form to round-off level.
  EXPECT_LT(damped_spring_error(Integrator::kRK4, 1e-3, 2.0), 1e-11);
  EXPECT_LT(damped_spring_error(Integrator::kRK4, 1e-3, 0.0), 1e-11);
}

TEST(Integrators, OneSpringOscillatesWithItsPeriod) {
  // Period 2 pi sqrt(m/k): time between downward zero crossings, measured with RK4.
  const double mass = 0.2, k = 2500.0;
  Model m = test::one_spring(mass, k, 0.0, 0.5, 0.01);
  m.integrator = Integrator::kRK4;
  State s = initial_state(m);
  IntegratorBuffers buf;
  Profile prof;
  const double h = 1e-5;
  std::vector<double> crossings;
  double prev = s.x(0, 1) - 0.5;
  for (int n = 1; n <= 20000; ++n) {
    integrate(m.integrator, m, s, h, buf, prof);
    const double now = s.x(0, 1) - 0.5;
    if (prev > 0.0 && now <= 0.0) crossings.push_back((n - 1) * h + h * prev / (prev - now));
    prev = now;
  }
  ASSERT_GE(crossings.size(), 3u);
  const double period = (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
  EXPECT_NEAR(period, 2.0 * M_PI * std::sqrt(mass / k), 1e-8);
}

// Convergence order: the slope of log error against log h over h = 1/100 .. 1/1600.
double measured_order(Integrator integ) {
  const double e1 = damped_spring_error(integ, 1.0 / 200), e2 = damped_spring_error(integ, 1.0 / 1600);
  return std::log(e1 / e2) / std::log(8.0);
}

TEST_P(EachIntegrator, ConvergesAtItsOrder) {
  double expected = 1.0;
  if (GetParam() == Integrator::kMidpoint) expected = 2.0;
  if (GetParam() == Integrator::kRK4) expected = 4.0;
  EXPECT_NEAR(measured_order(GetParam()), expected, 0.15) << integrator_name(GetParam());
}

INSTANTIATE_TEST_SUITE_P(All, EachIntegrator, ::testing::ValuesIn(test::all_integrators()), name_of);

// Largest |E - E0| / E0 over 20 periods of an undamped spring at w h = 0.05.
double energy_error(Integrator integ, double* final_ratio) {
  Model m = test::one_spring(1.0, 100.0, 0.0, 1.0, 0.1);
  m.integrator = integ;
  State s = initial_state(m);
  const double e0 = energy(m, s).total();
  IntegratorBuffers buf;
  Profile prof;
  double worst = 0.0;
  const double h = 0.005;
  const int n = static_cast<int>(20 * 2 * M_PI / 10.0 / h);
  for (int k = 0; k < n; ++k) {
    integrate(integ, m, s, h, buf, prof);
    worst = std::max(worst, std::abs(energy(m, s).total() - e0) / e0);
  }
  *final_ratio = energy(m, s).total() / e0;
  return worst;
}

TEST(Integrators, EnergyErrorOrdersRK4BelowSymplecticBelowExplicit) {
  double end_rk4, end_se, end_ee;
  const double rk4 = energy_error(Integrator::kRK4, &end_rk4);
  const double se = energy_error(Integrator::kSymplecticEuler, &end_se);
  const double ee = energy_error(Integrator::kExplicitEuler, &end_ee);
  EXPECT_LT(rk4, se);
  EXPECT_LT(se, ee);
  // Explicit Euler gains energy: each step multiplies it by 1 + (w h)^2.
  EXPECT_GT(end_ee, 1.5);
  // Symplectic Euler's error stays bounded, of order w h.
  EXPECT_LT(se, 0.06);
}

TEST(Integrators, ImplicitEulerLosesEnergyInsteadOfExploding) {
  // At w h = 5, far beyond any explicit method's reach, backward Euler decays.
  Model m = test::one_spring(0.2, 2500.0, 0.0, 1.0, 0.1);
  m.integrator = Integrator::kImplicitEuler;
  State s = initial_state(m);
  const double e0 = energy(m, s).total();
  s = run(m, s, 0.05, 100);
  EXPECT_TRUE(std::isfinite(s.x(0, 1)));
  EXPECT_LT(energy(m, s).total(), 0.01 * e0);
}

TEST(Integrators, PinnedParticlesHoldExactlyUnderEveryIntegrator) {
  for (Integrator integ : test::all_integrators()) {
    Model m = test::one_spring(0.2, 2500.0, 10.0, 1.0, 0.1);
    m.set_effects({Effect::kGravity, Effect::kSprings, Effect::kDampers});
    m.integrator = integ;
    const State s = run(m, initial_state(m), 1e-3, 200);
    EXPECT_EQ(s.x(0, 0), 0.0) << integrator_name(integ);
    EXPECT_EQ(s.x(1, 0), 0.0) << integrator_name(integ);
    EXPECT_EQ(s.v.col(0).squaredNorm(), 0.0) << integrator_name(integ);
  }
}

}  // namespace
}  // namespace swish
