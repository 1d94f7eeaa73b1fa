// The seeded thrower's aimed rule (the reference's, kept literal, is tested in
// simulation_test.cpp): its flight against its closed form, and every aimed throw of seeds 1 to 100
// landing in the reference basket.

#include "engine/thrower.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/simulation.hpp"
#include "scene/scene_loader.hpp"
#include "tests/engine/test_models.hpp"

namespace swish {
namespace {

TEST(Thrower, AimedThrowsStartWhereTheReferenceDrawsThemAndRepeat) {
  ThrowerSpec aimed, reference;
  aimed.seed = reference.seed = 42;
  aimed.count = reference.count = 10;
  reference.rule = ThrowRule::kReference;
  const auto a = seeded_throws(aimed), b = seeded_throws(aimed), r = seeded_throws(reference);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].position_m, r[i].position_m);
    EXPECT_EQ(a[i].velocity_m_s, b[i].velocity_m_s);  // same seed, same throws, bit for bit
    EXPECT_NE(a[i].velocity_m_s, r[i].velocity_m_s);
  }
}

// The flight the aimed rule solves, run by RK4 at a fine step: it passes the
// target at the flight time, with and without drag and wind.
TEST(Thrower, AnAimedFlightPassesThroughItsTarget) {
  for (double drag : {0.0, 0.5}) {
    ThrowerSpec spec;
    spec.target_m = {1.9, 2.5, 1.9};
    spec.drag_n_s_m = drag;
    spec.drag_force_n = drag > 0.0 ? Eigen::Vector3d(0.1, 0.0, -0.2) : Eigen::Vector3d::Zero();
    spec.flight_s = 1.3;
    const Eigen::Vector3d start(8.0, 8.0, 4.0);
    Throw t;
    t.position_m = start;
    t.velocity_m_s = aimed_velocity(spec, start);
    t.mass_kg = spec.mass_kg;
    t.radius_m = spec.radius_m;
    Model m = test::balls_only({t}, {Effect::kGravity, Effect::kAirDrag, Effect::kWind});
    m.air_drag_n_s_m = 0.5 * drag;
    m.wind_drag_n_s_m = 0.5 * drag;
    m.wind_m_s = drag > 0.0 ? Eigen::Vector3d(spec.drag_force_n / m.wind_drag_n_s_m) : Eigen::Vector3d::Zero();
    m.integrator = Integrator::kRK4;
    m.dt_s = 1e-4;
    State s = initial_state(m);
    Simulation sim(m, s);
    sim.run_until(s, spec.flight_s);
    EXPECT_LT((s.bx.col(0) - spec.target_m).norm(), 1e-6) << "drag " << drag;
  }
}

TEST(Thrower, EveryAimedThrowOfSeeds1To100LandsInTheBasket) {
  const std::string basket = std::string(SWISH_SOURCE_DIR) + "/scenes/basket.toml";
  int outside = 0;
  for (int seed = 1; seed <= 100; ++seed) {
    // The basket's three throws, 0.7 s apart instead of 2 s (to keep the test short).
    const Scene sc = load_scene(
        basket, {"thrower.seed=" + std::to_string(seed), "thrower.rule=\"aimed\"", "thrower.interval_s=0.7"});
    const Model& m = sc.model;
    const Eigen::Vector3d lo = m.rest_position_m.rowwise().minCoeff(), hi = m.rest_position_m.rowwise().maxCoeff();
    State s = initial_state(m);
    Simulation sim(m, s);
    sim.run_until(s, m.throws.back().time_s + 2.0);
    ASSERT_EQ(static_cast<std::size_t>(s.bx.cols()), m.throws.size());
    for (Eigen::Index b = 0; b < s.bx.cols(); ++b) {
      const Eigen::Vector3d c = s.bx.col(b);
      const bool inside = c.x() > lo.x() && c.x() < hi.x() && c.z() > lo.z() && c.z() < hi.z() && c.y() < hi.y();
      if (!inside) {
        ++outside;
        ADD_FAILURE() << "seed " << seed << ", ball " << b << " ended at " << c.transpose() << ", outside the basket";
      }
    }
  }
  EXPECT_EQ(outside, 0);
}

}  // namespace
}  // namespace swish
