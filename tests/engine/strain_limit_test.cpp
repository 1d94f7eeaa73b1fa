// Strain limiting (Provot 1995) bounds a string's stretch.

#include "engine/strain_limit.hpp"

#include <gtest/gtest.h>

#include "engine/simulation.hpp"
#include "tests/engine/test_models.hpp"

namespace swish {
namespace {

// A 1 kg particle on a soft 1 m spring pulled along it at 5 m/s: unlimited,
// it overshoots to about 1 + 5 / sqrt(k/m) = 2.1 m; limited to 10 %, the
// string never exceeds 1.1 m and the particle's outward speed is taken.
Model pulled_spring(bool limit) {
  Model m = test::one_spring(1.0, 20.0, 0.0, 1.0, 0.0);
  std::vector<Effect> fx{Effect::kSprings};
  if (limit) fx.push_back(Effect::kStrainLimit);
  m.set_effects(fx);
  m.max_stretch = 0.1;
  m.dt_s = 0.001;
  m.integrator = Integrator::kSymplecticEuler;
  m.monitor.enabled = false;
  return m;
}

double worst_stretch(const Model& m, double seconds) {
  State s = initial_state(m);
  s.v(0, 1) = 5.0;
  Simulation sim(m, s);
  double worst = 0.0;
  while (s.t_s < seconds) {
    sim.step(s);
    worst = std::max(worst, max_string_stretch(m, s));
  }
  return worst;
}

TEST(StrainLimit, BoundsTheStretch) {
  EXPECT_GT(worst_stretch(pulled_spring(false), 1.0), 1.8);
  const double limited = worst_stretch(pulled_spring(true), 1.0);
  EXPECT_LE(limited, 1.1 * (1.0 + 1e-3));
  EXPECT_GT(limited, 1.09);  // it reached the bound, so the test means something
}

TEST(StrainLimit, AbsentCostsNothing) {
  const Model m = pulled_spring(false);
  State s = initial_state(m);
  Simulation sim(m, s);
  sim.run_until(s, 0.1);
  EXPECT_EQ(sim.profile().of(Effect::kStrainLimit), 0);
}

}  // namespace
}  // namespace swish
