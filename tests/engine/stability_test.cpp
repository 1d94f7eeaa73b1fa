// The stable-dt estimate and the monitor's diagnosis.

#include "stability.hpp"

#include <gtest/gtest.h>

#include "scene_loader.hpp"
#include "simulation.hpp"
#include "test_models.hpp"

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

TEST(StabilityMonitor, StopsTheReferenceExplosionWithADiagnosis) {
  const Scene sc = load_scene(kBasket, {"net.structural.damper_n_s_m=150"});
  State s = initial_state(sc.model);
  Simulation sim(sc.model, s);
  try {
    sim.run_until(s, 2.0);
    FAIL() << "the run should have been stopped";
  } catch (const InstabilityError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("explicit_euler"), std::string::npos) << what;
    EXPECT_NE(what.find("damper 150"), std::string::npos) << what;
    EXPECT_NE(what.find("particles of 0.2 kg"), std::string::npos) << what;
    EXPECT_NE(what.find("dt_s below"), std::string::npos) << what;
    EXPECT_LT(e.t_s, 1.0);
    EXPECT_GT(e.t_s, 0.0);
  }
}

TEST(StabilityMonitor, StopsNonFiniteValues) {
  Model m = test::one_spring(0.2, 2500.0, 0.0, 1.0, 0.1);
  State s = initial_state(m);
  Simulation sim(m, s);
  s.v(0, 1) = std::nan("");
  EXPECT_THROW(sim.step(s), InstabilityError);
}

TEST(StabilityMonitor, StopsSpeedsAboveTheBound) {
  Model m = test::one_spring(0.2, 2500.0, 0.0, 1.0, 0.1);
  m.monitor.max_speed_m_s = 10.0;
  State s = initial_state(m);
  Simulation sim(m, s);
  s.v(1, 1) = 11.0;
  EXPECT_THROW(sim.step(s), InstabilityError);
}

}  // namespace
}  // namespace swish
