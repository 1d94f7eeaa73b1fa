// Wind on the net's cells (engine/effects/cell_wind.cpp) against its closed
// form: a free triangle of three knots of mass m in a steady wind w feels
// c A (n . (w - v)) n, so its velocity along n relaxes to n . w with the time
// constant tau = 3 m / (c A), and it never moves across n.

#include "engine/effects/cell_wind.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/energy.hpp"
#include "engine/simulation.hpp"
#include "scene/scene_loader.hpp"
#include "tests/engine/test_models.hpp"

namespace swish {
namespace {

constexpr double kMass = 0.05, kDrag = 2.0, kWindSpeed = 4.0;

// A right triangle of legs 1 m (area 0.5 m^2), tilted by `tilt` about x out
// of the x-z plane, in a wind along +y.
Model triangle(double tilt_rad, Integrator integ) {
  Eigen::Matrix3Xd x(3, 3);
  x.col(0) = Eigen::Vector3d(0, 0, 0);
  x.col(1) = Eigen::Vector3d(1, 0, 0);
  x.col(2) = Eigen::Vector3d(0, std::sin(tilt_rad), std::cos(tilt_rad));
  Model m = test::particles(x, kMass, {Effect::kCellWind});
  m.surface = {{0, 1, 2}};
  m.wind_m_s = {0.0, kWindSpeed, 0.0};
  find_effect<CellWind>(m)->drag_n_s_m3 = kDrag;
  m.integrator = integ;
  m.dt_s = 1e-3;
  return m;
}

Eigen::Vector3d unit_normal(const State& s) {
  return (s.x.col(1) - s.x.col(0)).cross(s.x.col(2) - s.x.col(0)).normalized();
}

TEST(CellWind, TriangleRelaxesToTheWindAcrossIt) {
  for (const double tilt : {0.0, 0.5, 1.2}) {
    const Model m = triangle(tilt, Integrator::kRK4);
    State s = initial_state(m);
    const Eigen::Vector3d n = unit_normal(s), x0 = s.x.col(0);
    const double wn = n.dot(m.wind_m_s), tau = 3.0 * kMass / (kDrag * 0.5);
    Simulation sim(m, s);
    const double t = 1.0;
    sim.run_until(s, t);
    // Displacement along n: wn (t - tau (1 - e^(-t/tau))); none across it.
    const Eigen::Vector3d d = s.x.col(0) - x0;
    EXPECT_NEAR(d.dot(n), wn * (t - tau * (1.0 - std::exp(-t / tau))), 1e-9) << tilt;
    EXPECT_LT((d - d.dot(n) * n).norm(), 1e-12) << tilt;
    EXPECT_NEAR(s.v.col(1).dot(n), wn * (1.0 - std::exp(-t / tau)), 1e-9) << tilt;
    // The triangle moves as one: it does not turn.
    EXPECT_LT((unit_normal(s) - n).norm(), 1e-12) << tilt;
    // The push's power is c A (n . w) (n . v).
    EXPECT_NEAR(power_in(m, s), kDrag * 0.5 * wn * s.v.col(0).dot(n), 1e-9) << tilt;
  }
}

TEST(CellWind, EdgeOnFeelsNothing) {
  const Model m = triangle(M_PI / 2.0, Integrator::kRK4);  // the wind lies in the cell's plane
  State s = initial_state(m);
  const Eigen::Matrix3Xd x0 = s.x;
  Simulation sim(m, s);
  sim.run_until(s, 0.5);
  EXPECT_LT((s.x - x0).norm(), 1e-12);
}

TEST(CellWind, EveryIntegratorConverges) {
  // Error at t = 0.5 s against the closed form, halving dt: order 1 or better.
  for (Integrator integ : test::all_integrators()) {
    double err[2];
    for (int k = 0; k < 2; ++k) {
      Model m = triangle(0.5, integ);
      m.dt_s = k == 0 ? 0.02 : 0.01;
      State s = initial_state(m);
      const Eigen::Vector3d n = unit_normal(s), x0 = s.x.col(0);
      const double wn = n.dot(m.wind_m_s), tau = 3.0 * kMass / (kDrag * 0.5), t = 0.5;
      Simulation sim(m, s);
      sim.run_until(s, t);
      err[k] = std::abs((s.x.col(0) - x0).dot(n) - wn * (t - tau * (1.0 - std::exp(-t / tau))));
    }
    EXPECT_GT(err[0] / err[1], 1.8) << integrator_name(integ);
  }
}

TEST(CellWind, MonitorCountsItsWork) {
  // A cloth blown from rest gains kinetic energy from the wind alone: the
  // monitor, counting the push's work, lets it run.
  const std::string cloth = std::string(SWISH_SOURCE_DIR) + "/scenes/cloth.toml";
  const Scene sc = load_scene(
      cloth, {"net.points=[12,12]", "effects.cell_wind=true", "world.wind_m_s=[0,0,30]", "cell_wind.drag_n_s_m3=3"});
  ASSERT_TRUE(sc.model.has(Effect::kCellWind));
  State s = initial_state(sc.model);
  Simulation sim(sc.model, s);
  EXPECT_NO_THROW(sim.run_until(s, 1.0));
  EXPECT_GT(sim.monitor().injected_j(), 1.0);
  EXPECT_GT(sim.profile().of(Effect::kCellWind), 0);
}

}  // namespace
}  // namespace swish
