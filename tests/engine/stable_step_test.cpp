// The stable-step estimate against closed forms (one spring, a chain's top
// mode) and against runs just below and above it.

#include "engine/stable_step.hpp"

#include <gtest/gtest.h>

#include "engine/simulation.hpp"
#include "scene/scene_loader.hpp"
#include "tests/engine/test_models.hpp"

namespace swish {
namespace {

const std::string kBasket = std::string(SWISH_SOURCE_DIR) + "/scenes/basket.toml";

TEST(StabilityEstimate, OneSpringMatchesTheClosedForm) {
  // One free particle on a spring to a pinned anchor: w^2 = k/m exactly.
  const Model m = test::one_spring(0.2, 2500.0, 0.0, 1.0, 0.0);
  const StabilityEstimate e = estimate_stability(m);
  EXPECT_NEAR(e.omega2_max, 2500.0 / 0.2, 1e-6);
  // Symplectic Euler holds for w h <= 2, RK4 for w h <= 2 sqrt(2).
  const double w = std::sqrt(2500.0 / 0.2);
  EXPECT_NEAR(e.max_dt_s[static_cast<int>(Integrator::kSymplecticEuler)], 2.0 / w, 1e-9);
  EXPECT_NEAR(e.max_dt_s[static_cast<int>(Integrator::kRK4)], 2.0 * std::sqrt(2.0) / w, 1e-6);
  // Undamped, explicit Euler and midpoint gain energy at any step.
  EXPECT_EQ(e.max_dt_s[static_cast<int>(Integrator::kExplicitEuler)], 0.0);
  EXPECT_EQ(e.max_dt_s[static_cast<int>(Integrator::kMidpoint)], 0.0);
  EXPECT_TRUE(std::isinf(e.max_dt_s[static_cast<int>(Integrator::kImplicitEuler)]));
}

TEST(StabilityEstimate, DampedSpringExplicitEulerLimit) {
  // Overdamped top mode: explicit Euler needs h <= 2 / |lambda_fast|.
  const double m = 0.2, k = 2500.0, c = 150.0;
  const StabilityEstimate e = estimate_stability(test::one_spring(m, k, c, 1.0, 0.0));
  const double g = c / m, lam = g / 2 + std::sqrt(g * g / 4 - k / m);
  EXPECT_NEAR(e.max_dt_s[static_cast<int>(Integrator::kExplicitEuler)], 2.0 / lam, 1e-6);
}

// The estimate draws the line where the runs do: on the basket, explicit
// Euler at dt 1 ms holds with damper 50 and blows up with damper 150.
TEST(StabilityEstimate, PredictsTheBasketRuns) {
  for (double kd : {50.0, 150.0}) {
    const Scene sc = load_scene(kBasket, {"net.structural.damper_n_s_m=" + std::to_string(kd), "thrower.count=0"});
    const StabilityEstimate e = estimate_stability(sc.model);
    const bool predicted_stable = e.max_dt_s[0] >= sc.model.dt_s;
    State s = initial_state(sc.model);
    Simulation sim(sc.model, s);
    bool stable = true;
    try {
      sim.run_until(s, 2.0);
    } catch (const InstabilityError&) {
      stable = false;
    }
    EXPECT_EQ(predicted_stable, stable) << "damper " << kd;
    EXPECT_EQ(stable, kd == 50.0);
  }
}

}  // namespace
}  // namespace swish

namespace swish {
namespace {

// One free knot of mass m on a spring along `dir` to a pinned anchor,
// displaced by x0 along it.
Model spring_along(const Eigen::Vector3d& dir, double mass_kg, double k, double c, double x0_m) {
  const Eigen::Vector3d u = dir.normalized();
  Eigen::Matrix3Xd x(3, 2);
  x.col(0).setZero();
  x.col(1) = (1.0 + x0_m) * u;
  std::vector<Effect> fx{Effect::kSprings};
  if (c > 0.0) fx.push_back(Effect::kDampers);
  Model m = test::particles(x, mass_kg, fx);
  m.pinned[0] = 1;
  for (int kind = 0; kind < kSpringKinds; ++kind) m.springs[kind].stiffness_n_m = m.springs[kind].damper_n_s_m = 0.0;
  SpringSet& s = m.springs[1];  // a shear spring, as in the case
  s.i = {0};
  s.j = {1};
  s.rest_m = {1.0};
  s.stiffness_n_m = k;
  s.damper_n_s_m = c;
  m.monitor.enabled = false;
  m.finalize();
  return m;
}

// How far the knot strays from its rest point over `steps` steps, in units
// of its first displacement: the largest distance over the last fifth of the
// run, or infinity once it passes 1000 (growth, stopped while the motion is
// still linear: a saturated nonlinear orbit would read as bounded).
double growth(const Model& model, Integrator integ, double dt, int steps) {
  Model m = model;
  m.integrator = integ;
  m.dt_s = dt;
  State s = initial_state(m);
  Simulation sim(m, s);
  const Eigen::Vector3d rest = m.rest_position_m.col(1).normalized();
  const double x0 = (s.x.col(1) - rest).norm();
  double last = 0.0;
  for (int k = 0; k < steps; ++k) {
    sim.step(s);
    const double d = (s.x.col(1) - rest).norm() / x0;
    if (!(d < 1000.0)) return std::numeric_limits<double>::infinity();
    if (k >= steps - steps / 5) last = std::max(last, d);
  }
  return last;
}

const std::vector<Eigen::Vector3d> kDirections = {{1, 0, 0},  {0, 1, 0},  {0, 0, 1},         {1, 0, 1},
                                                  {-1, 0, 1}, {1, -1, 1}, {0.3, -0.8, 0.52}, {-2, 7, 3}};

// Every direction, including the 45-degree one a start vector of +-1
// entries was orthogonal to (it reported omega 0 and "any dt").
TEST(StabilityEstimate, OneSpringInEveryDirection) {
  for (const Eigen::Vector3d& d : kDirections) {
    const StabilityEstimate e = estimate_stability(spring_along(d, 1.0, 100.0, 0.0, 0.01));
    EXPECT_NEAR(e.omega2_max, 100.0, 1e-9) << d.transpose();
    EXPECT_NEAR(e.max_dt_s[static_cast<int>(Integrator::kSymplecticEuler)], 0.2, 1e-9) << d.transpose();
  }
}

// N free knots in a line between pinned ends: the top mode of a fixed-fixed
// chain, w^2 = 4 k/m sin^2(N pi / (2 (N + 1))).
TEST(StabilityEstimate, AChainsTopModeMatchesTheClosedForm) {
  for (int n : {1, 2, 5, 12}) {
    Eigen::Matrix3Xd x(3, n + 2);
    for (int p = 0; p < n + 2; ++p) x.col(p) = Eigen::Vector3d(0.5 * p, 1.0, -0.25 * p);
    Model m = test::particles(x, 0.3, {Effect::kSprings});
    m.pinned[0] = m.pinned[static_cast<std::size_t>(n + 1)] = 1;
    SpringSet& s = m.springs[0];
    for (int p = 0; p <= n; ++p) {
      s.i.push_back(p);
      s.j.push_back(p + 1);
      s.rest_m.push_back((x.col(p) - x.col(p + 1)).norm());
    }
    s.stiffness_n_m = 800.0;
    m.finalize();
    const double pi = std::acos(-1.0), sn = std::sin(n * pi / (2.0 * (n + 1)));
    EXPECT_NEAR(estimate_stability(m).omega2_max, 4.0 * 800.0 / 0.3 * sn * sn, 1e-6 * 800.0 / 0.3) << n;
  }
}

// Each integrator's estimate against runs at 0.9 and 1.1 times it: a damped
// spring (explicit Euler's limit h = c/k, midpoint's and RK4's from their
// polynomials) and an undamped one (symplectic Euler's h = 2/w).
TEST(StabilityEstimate, RunsHoldBelowTheEstimateAndGrowAbove) {
  for (const Eigen::Vector3d& d : {kDirections[3], kDirections[6]})
    for (double c : {0.0, 0.5, 30.0})
      for (Integrator integ :
           {Integrator::kExplicitEuler, Integrator::kSymplecticEuler, Integrator::kMidpoint, Integrator::kRK4}) {
        // A small displacement, so that growth stays linear over the run.
        const Model m = spring_along(d, 1.0, 100.0, c, 1e-6);
        const double h = estimate_stability(m).max_dt_s[static_cast<int>(integ)];
        const std::string what = std::string(integrator_name(integ)) + ", damper " + std::to_string(c);
        if (h == 0.0) {
          EXPECT_TRUE(std::isinf(growth(m, integ, 1e-2, 1000000))) << what << ": called unstable at any dt";
          continue;
        }
        const int steps = std::min(100000, static_cast<int>(5000.0 / (h * std::max(1.0, c))));
        // Below: bounded (a symplectic orbit near its limit is an ellipse a
        // few times longer than the start); above: growing without bound.
        EXPECT_LT(growth(m, integ, 0.9 * h, steps), 5.0) << what << " at 0.9 x " << h;
        EXPECT_TRUE(std::isinf(growth(m, integ, 1.1 * h, steps))) << what << " at 1.1 x " << h;
      }
}

// Equal dampers on springs of unequal stiffness: the dampers' fastest mode
// is not the stiffest mode, and bounds explicit Euler first. On the basket
// (no ball) the estimate put the line at 49.5 N s/m while runs exploded from
// 42.5; the line is now where the runs draw it.
TEST(StabilityEstimate, EqualDampersOnTheBasket) {
  auto with = [](double kd) {
    const std::string v = std::to_string(kd);
    return load_scene(kBasket, {"thrower.count=0", "net.structural.damper_n_s_m=" + v, "net.shear.damper_n_s_m=" + v,
                                "net.bending.damper_n_s_m=" + v});
  };
  auto explodes = [](const Scene& sc) {
    State s = initial_state(sc.model);
    Simulation sim(sc.model, s);
    try {
      sim.run_until(s, 2.0);
    } catch (const InstabilityError&) {
      return true;
    }
    return false;
  };
  for (double kd : {38.0, 46.0}) {
    const Scene sc = with(kd);
    const bool predicted = estimate_stability(sc.model).max_dt_s[0] >= sc.model.dt_s;
    EXPECT_EQ(predicted, !explodes(sc)) << "damper " << kd;
    EXPECT_EQ(predicted, kd < 42.0) << "damper " << kd;
  }
}

}  // namespace
}  // namespace swish
