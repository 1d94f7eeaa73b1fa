// Magnus lift (engine/effects/magnus.cpp) against its closed form: with no
// other force, F = S (omega x v) turns the velocity about omega at the
// constant rate W = S |omega| / m, so a ball thrown across its spin axis
// runs a circle of radius |v| / W.

#include "engine/effects/magnus.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/simulation.hpp"
#include "scene/scene_loader.hpp"
#include "tests/engine/test_models.hpp"

namespace swish {
namespace {

constexpr double kS = 0.01, kMass = 0.5, kSpin = 50.0, kSpeed = 3.0;  // W = 1 rad/s, radius 3 m

Model spinning_ball(Integrator integ, double dt, Eigen::Vector3d spin_axis) {
  Throw t;
  t.position_m = {0.0, 2.0, 0.0};
  t.velocity_m_s = {kSpeed, 0.0, 0.0};
  t.spin_rad_s = kSpin * spin_axis;
  t.mass_kg = kMass;
  t.radius_m = 0.1;
  Model m = test::balls_only({t}, {Effect::kMagnus});
  find_effect<MagnusLift>(m)->coefficient_kg = kS;
  m.integrator = integ;
  m.dt_s = dt;
  return m;
}

// The closed form at t: x0 + R (sin(W t) e_v + (1 - cos(W t)) e_n), e_n = omega^ x v^.
Eigen::Vector3d circle(const Model& m, double t) {
  const Throw& th = m.throws[0];
  const double w = kS * th.spin_rad_s.norm() / kMass, r = kSpeed / w;
  const Eigen::Vector3d ev = th.velocity_m_s.normalized(), en = th.spin_rad_s.normalized().cross(ev);
  return th.position_m + r * (std::sin(w * t) * ev + (1.0 - std::cos(w * t)) * en);
}

Eigen::Vector3d run(const Model& m, double t_end, State* out = nullptr) {
  State s = initial_state(m);
  Simulation sim(m, s);
  sim.run_until(s, t_end);
  if (out) *out = s;
  return s.bx.col(0);
}

TEST(Magnus, Rk4FollowsTheCircle) {
  // Backspin (omega along -z for a ball moving +x) lifts it; topspin dips it.
  for (const Eigen::Vector3d& axis : {Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0, 0, -1), Eigen::Vector3d(0, 1, 0)}) {
    const Model m = spinning_ball(Integrator::kRK4, 1e-3, axis);
    State s;
    const Eigen::Vector3d x = run(m, 2.0, &s);
    EXPECT_LT((x - circle(m, 2.0)).norm(), 1e-9) << axis.transpose();
    // Normal to the velocity, it does no work: the speed holds.
    EXPECT_NEAR(s.bv.col(0).norm(), kSpeed, 1e-10);
  }
}

TEST(Magnus, SmallTimesBendThePathAsTheAnalyticOne) {
  // For small t the path is x0 + v t + (S / m)(omega x v) t^2 / 2 (the
  // circle's Taylor series): every integrator is within its order of it.
  for (Integrator integ : test::all_integrators()) {
    const Model m = spinning_ball(integ, 1e-3, {0, 0, 1});
    const double t = 0.1;
    const Eigen::Vector3d x = run(m, t);
    const Eigen::Vector3d lift = (kS / kMass) * m.throws[0].spin_rad_s.cross(m.throws[0].velocity_m_s);
    const Eigen::Vector3d parabola = m.throws[0].position_m + t * m.throws[0].velocity_m_s + 0.5 * t * t * lift;
    // The lift's displacement is 1.5 cm here; first-order integrators miss it by dt/t of it.
    EXPECT_NEAR(x.y() - m.throws[0].position_m.y(), 0.5 * t * t * lift.y(), 0.02 * 0.5 * t * t * lift.y())
        << integrator_name(integ);
    EXPECT_LT((x - parabola).norm(), 1e-3) << integrator_name(integ);  // the circle's t^3 term: 5e-4
  }
}

TEST(Magnus, ConvergesAtRk4sOrder) {
  const Model coarse = spinning_ball(Integrator::kRK4, 0.05, {0, 0, 1});
  const Model fine = spinning_ball(Integrator::kRK4, 0.025, {0, 0, 1});
  const double e1 = (run(coarse, 2.0) - circle(coarse, 2.0)).norm();
  const double e2 = (run(fine, 2.0) - circle(fine, 2.0)).norm();
  EXPECT_NEAR(std::log2(e1 / e2), 4.0, 0.3);
}

TEST(Magnus, LoaderSectionSetsTheCoefficient) {
  const std::string scene = R"(
[effects]
magnus = true
[magnus]
coefficient_kg = 0.004
[net]
shape = "flat"
points = [3, 3]
size_m = [1, 1]
)";
  Scene sc = load_scene_text(scene, "magnus.toml");
  ASSERT_NE(find_effect<MagnusLift>(sc.model), nullptr);
  EXPECT_EQ(find_effect<MagnusLift>(sc.model)->coefficient_kg, 0.004);
  Scene set = load_scene_text(scene, "magnus.toml", {"magnus.coefficient_kg=0.002"});
  EXPECT_EQ(find_effect<MagnusLift>(set.model)->coefficient_kg, 0.002);
  // Off, it is not there, whatever its section says.
  Scene off = load_scene_text(scene, "magnus.toml", {"effects.magnus=false"});
  EXPECT_EQ(find_effect<MagnusLift>(off.model), nullptr);
  EXPECT_THROW(load_scene_text(scene, "magnus.toml", {"magnus.coefficient_kg=-1"}), SceneError);
}

}  // namespace
}  // namespace swish
