// Strain limiting (Provot 1995) bounds a string's stretch.

#include "engine/strain_limit.hpp"

#include <gtest/gtest.h>

#include <cmath>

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

// Without the effect the string overshoots as an undamped oscillator does,
// to 1 + v / sqrt(k/m); with a limit the string never reaches, the run is
// the same bit for bit as the run without the effect: it touches nothing it
// does not limit.
TEST(StrainLimit, AbsentTheStringOvershootsAsTheClosedFormSays) {
  EXPECT_NEAR(worst_stretch(pulled_spring(false), 1.0), 1.0 + 5.0 / std::sqrt(20.0), 0.01);
}

TEST(StrainLimit, ALimitNeverReachedChangesNothing) {
  const Model without = pulled_spring(false);
  Model with = pulled_spring(true);
  with.max_stretch = 2.0;  // the overshoot reaches 2.12 rest lengths, short of 3
  State a = initial_state(without), b = initial_state(with);
  a.v(0, 1) = b.v(0, 1) = 5.0;
  Simulation run_a(without, a), run_b(with, b);
  double worst = 0.0;
  for (int n = 0; n < 1000; ++n) {
    run_a.step(a);
    run_b.step(b);
    ASSERT_EQ(state_hash(a), state_hash(b)) << "step " << n;
    worst = std::max(worst, max_string_stretch(with, b));
  }
  EXPECT_GT(worst, 2.0);  // far past the 10 % the other tests limit it to
}

}  // namespace
}  // namespace swish
