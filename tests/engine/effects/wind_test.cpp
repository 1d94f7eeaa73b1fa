// The wind effect: drag relative to moving air, c (w - v), against its
// closed form, and a pinned cloth in a breeze that the stability monitor
// must not take for an explosion (it counts the wind's work as put in).

#include <gtest/gtest.h>

#include <cmath>

#include "engine/energy.hpp"
#include "engine/simulation.hpp"
#include "scene/scene_loader.hpp"
#include "tests/engine/test_models.hpp"

namespace swish {
namespace {

// A free particle in a wind w from rest: v = w (1 - e^(-t/tau)), tau = m / c,
// x = w (t - tau (1 - e^(-t/tau))); the wind's work on it is c w . x.
TEST(Wind, AFreeParticleApproachesTheWindsSpeed) {
  const double mass = 0.2, c = 0.1, w = 3.0, t = 2.0, tau = mass / c;
  const double v_exact = w * (1.0 - std::exp(-t / tau)), x_exact = w * (t - tau * (1.0 - std::exp(-t / tau)));
  for (Integrator integ : test::all_integrators()) {
    Model m = test::particles(Eigen::Matrix3Xd::Zero(3, 1), mass, {Effect::kWind});
    m.wind_m_s = {w, 0.0, 0.0};
    m.wind_drag_n_s_m = c;
    m.integrator = integ;
    m.dt_s = 1e-3;
    State s = initial_state(m);
    Simulation sim(m, s);
    sim.run_until(s, t);
    // First-order methods are off by about dt / (2 tau) of the change.
    const double tol = integ == Integrator::kRK4 ? 1e-9 : integ == Integrator::kMidpoint ? 1e-6 : 2e-3;
    EXPECT_NEAR(s.v(0, 0), v_exact, tol * w) << integrator_name(integ);
    EXPECT_NEAR(s.x(0, 0), x_exact, tol * w * t) << integrator_name(integ);
    EXPECT_NEAR(s.v(1, 0), 0.0, 1e-12);
    EXPECT_NEAR(sim.monitor().injected_j(), c * w * x_exact, 2e-3 * c * w * x_exact) << integrator_name(integ);
    EXPECT_GT(sim.profile().of(Effect::kWind), 0);
  }
}

// The cloth, flat and pinned along its border, in an updraft across it: it
// is pushed up against its sag, settles, and no integrator's monitor stops
// it (its push, 0.2 N s/m x 12 m/s a knot, outweighs the knots' 1.96 N).
TEST(Wind, AnUpdraftLiftsAPinnedClothWithoutTrippingTheMonitor) {
  auto mean_height = [](const char* integ, bool wind, double* injected) {
    const Scene sc = load_scene(
        std::string(SWISH_SOURCE_DIR) + "/scenes/cloth.toml",
        {"net.points=[16,16]", std::string("effects.wind=") + (wind ? "true" : "false"), "world.wind_m_s=[0,12,0]",
         "world.wind_drag_n_s_m=0.2", std::string("simulation.integrator=") + integ});
    State s = initial_state(sc.model);
    Simulation sim(sc.model, s);
    sim.run_until(s, 2.0);
    *injected = sim.monitor().injected_j();
    double y = 0.0;
    int free = 0;
    for (Eigen::Index p = 0; p < s.x.cols(); ++p)
      if (sc.model.inv_mass[p] != 0.0) {
        y += s.x(1, p);
        ++free;
      }
    return y / free;
  };
  for (const char* integ : {"symplectic_euler", "rk4", "implicit_euler"}) {
    double put_in = 0.0, none = 0.0;
    double lifted = 0.0, sagging = 0.0;
    ASSERT_NO_THROW(lifted = mean_height(integ, true, &put_in)) << integ;
    sagging = mean_height(integ, false, &none);
    EXPECT_LT(sagging, 1.0) << integ;  // the cloth's plane is y = 1
    EXPECT_GT(lifted, 1.0) << integ;   // pushed up past it
    EXPECT_LT(lifted, 2.0) << integ;
    EXPECT_GT(put_in, 0.0) << integ;
    EXPECT_EQ(none, 0.0) << integ;
  }
}

// Off, it is not there: a scene that sets a wind but does not turn the
// effect on holds no wind object, does no wind work, and ends in the very
// state of the same scene with no wind set at all.
TEST(Wind, OffCostsNothing) {
  const std::string cloth = std::string(SWISH_SOURCE_DIR) + "/scenes/cloth.toml";
  const Scene windy = load_scene(cloth, {"net.points=[16,16]", "world.wind_m_s=[0,0,8]"});
  const Scene calm = load_scene(cloth, {"net.points=[16,16]", "world.wind_m_s=[0,0,0]"});
  ASSERT_FALSE(windy.model.has(Effect::kWind));
  EXPECT_EQ(windy.model.forces.size(), calm.model.forces.size());
  EXPECT_FALSE(has_power_in(windy.model));
  State a = initial_state(windy.model), b = initial_state(calm.model);
  Simulation run_a(windy.model, a), run_b(calm.model, b);
  run_a.run_until(a, 0.1);
  run_b.run_until(b, 0.1);
  EXPECT_EQ(run_a.profile().of(Effect::kWind), 0);
  EXPECT_EQ(state_hash(a), state_hash(b));
  EXPECT_GT(a.x.cwiseAbs().maxCoeff(), 0.0);
}

}  // namespace
}  // namespace swish
