// Bodies come to rest at every step a scene may use (issue 12): a ball
// rolling on the ground stops where the closed form says and stays there; a
// ball lying in the net stays put. Every integrator at dt 1 ms, 4 ms and
// 1/60 s (where the integrator is stable on the net, by the estimate).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "engine/simulation.hpp"
#include "engine/stable_step.hpp"
#include "scene/scene_loader.hpp"
#include "tests/engine/test_models.hpp"

namespace swish {
namespace {

const double kSteps[] = {0.001, 0.004, 1.0 / 60.0};
const double kSettle_s = 5.0;  // a ball laid in the net settles for this long

Model rolling_ball(Integrator integ, double dt, double v0, bool rolling) {
  Throw t;
  t.position_m = {0.0, 0.1, 0.0};
  t.velocity_m_s = {v0, 0.0, 0.0};
  // Rolling: w = v / r about -z; otherwise it starts sliding.
  if (rolling) t.spin_rad_s = {0.0, 0.0, -v0 / 0.1};
  t.radius_m = 0.1;
  t.mass_kg = 1.0;
  Model m = test::balls_only({t}, {Effect::kGravity, Effect::kBallGround, Effect::kBallSpin});
  m.ground_y_m = 0.0;
  m.ball_friction = 0.3;
  m.ground_rolling_resistance = 0.15;
  m.integrator = integ;
  m.dt_s = dt;
  return m;
}

// Runs until the ball has stopped (speed and spin exactly zero, or below
// 1e-9) and 2 s more; returns where it stopped and whether it stayed.
struct Stop {
  double x_m = 0.0;
  double t_s = -1.0;
  double moved_after_m = 0.0;
};

Stop roll_to_rest(const Model& m, double seconds) {
  State s = initial_state(m);
  Simulation sim(m, s);
  Stop stop;
  while (s.t_s < seconds) {
    sim.step(s);
    const bool still = s.bv.col(0).norm() < 1e-9 && s.bw.col(0).norm() < 1e-9;
    if (still && stop.t_s < 0.0) {
      stop.t_s = s.t_s;
      stop.x_m = s.bx(0, 0);
    }
    if (stop.t_s >= 0.0) {
      stop.moved_after_m = std::max(stop.moved_after_m, std::abs(s.bx(0, 0) - stop.x_m));
      if (s.t_s > stop.t_s + 2.0) break;
    }
  }
  return stop;
}

TEST(Rest, ARollingBallStopsWhereTheClosedFormSaysAndStaysStopped) {
  // Rolling without slipping against rolling resistance c: a = 5/7 c g, so
  // it stops after v0^2 / (2 a).
  const double v0 = 3.0, c = 0.15, g = 9.8;
  const double distance = v0 * v0 / (2.0 * 5.0 / 7.0 * c * g);
  for (Integrator integ : test::all_integrators())
    for (double dt : kSteps) {
      const Stop stop = roll_to_rest(rolling_ball(integ, dt, v0, true), 10.0);
      ASSERT_GE(stop.t_s, 0.0) << integrator_name(integ) << " dt " << dt << ": never stopped";
      EXPECT_NEAR(stop.x_m, distance, 0.01 * distance) << integrator_name(integ) << " dt " << dt;
      EXPECT_EQ(stop.moved_after_m, 0.0) << integrator_name(integ) << " dt " << dt << ": crept after stopping";
    }
}

TEST(Rest, ASlidingBallStartsRollingThenStopsForGood) {
  // Sliding first: friction mu g slows it and spins it up (rolling
  // resistance against the spin) until v = w r at t1 = v0 / (g (mu + 5/2
  // (mu - c))); then it rolls to rest as above.
  const double v0 = 3.0, mu = 0.3, c = 0.15, g = 9.8;
  const double t1 = v0 / (g * (mu + 2.5 * (mu - c))), v1 = v0 - mu * g * t1;
  const double distance = v0 * t1 - 0.5 * mu * g * t1 * t1 + v1 * v1 / (2.0 * 5.0 / 7.0 * c * g);
  for (Integrator integ : test::all_integrators())
    for (double dt : kSteps) {
      const Stop stop = roll_to_rest(rolling_ball(integ, dt, v0, false), 10.0);
      ASSERT_GE(stop.t_s, 0.0) << integrator_name(integ) << " dt " << dt << ": never stopped";
      // The step's own error: positions advance before each step's friction, and the
      // change from sliding to rolling falls on a step: up to v0 dt.
      EXPECT_NEAR(stop.x_m, distance, 0.01 * distance + v0 * dt) << integrator_name(integ) << " dt " << dt;
      EXPECT_EQ(stop.moved_after_m, 0.0) << integrator_name(integ) << " dt " << dt << ": crept after stopping";
    }
}

TEST(Rest, ABallInTheNetStaysPut) {
  // The flat net; a 1 kg ball of 0.1 m laid on its centre, 5 s to
  // settle (kSettle_s), then it must move less than 1 mm in 5 s.
  for (Integrator integ : test::all_integrators())
    for (double dt : kSteps) {
      const Scene sc = load_scene(
          std::string(SWISH_SOURCE_DIR) + "/tests/engine/data/flatnet.toml",
          {std::string("simulation.integrator=") + integrator_name(integ), "simulation.dt_s=" + std::to_string(dt),
           "throws=[{time_s=0.0,position_m=[0.0,1.11,0.0],velocity_m_s=[0.0,0.0,0.0],"
           "radius_m=0.1,mass_kg=1.0}]"});
      const Model& m = sc.model;
      if (integ != Integrator::kImplicitEuler && estimate_stability(m).max_dt_s[static_cast<int>(integ)] < dt) continue;
      State s = initial_state(m);
      Simulation sim(m, s);
      sim.run_until(s, kSettle_s);
      const Eigen::Vector3d settled = s.bx.col(0);
      double moved = 0.0;
      while (s.t_s < kSettle_s + 5.0 - 0.5 * dt) {
        sim.step(s);
        moved = std::max(moved, (s.bx.col(0) - settled).norm());
      }
      EXPECT_LT(moved, 1e-3) << integrator_name(integ) << " dt " << dt;
    }
}

// A ball lying in the net is still (issue 33: speed 0 to 1 mm/s), under
// every integrator: on a knot, in a cell, off the centre, and a ball 15
// times a knot's mass on a string. Contacts answer after the integrator has
// moved everything; a resting contact must not leave the ball sinking into
// the knots by a step's fall and pushed back out, nor bounce a heavy ball
// on the approach one step of its weight makes. Laid 1 cm above the net,
// each has rolled to its rest and stopped ringing by 6.5 s; measured over
// the next second (the worst: 0.66 mm/s RMS, 1.05 at most).
struct Laid {
  const char* where;
  double x_m, z_m, mass_kg;
};

TEST(Rest, ABallInTheNetIsStill) {
  const Laid cases[] = {{"on a knot", 0.0, 0.0, 1.0},
                        {"in a cell", 0.1, 0.1, 1.0},
                        {"off the centre", 0.5, -0.3, 1.0},
                        {"heavy, on a string", 0.1, 0.0, 3.0}};
  for (Integrator integ : test::all_integrators())
    for (const Laid& c : cases) {
      const Scene sc =
          load_scene(std::string(SWISH_SOURCE_DIR) + "/tests/engine/data/flatnet.toml",
                     {std::string("simulation.integrator=") + integrator_name(integ),
                      "throws=[{time_s=0.0,position_m=[" + std::to_string(c.x_m) + ",1.11," + std::to_string(c.z_m) +
                          "],velocity_m_s=[0.0,0.0,0.0],radius_m=0.1,mass_kg=" + std::to_string(c.mass_kg) + "}]"});
      State s = initial_state(sc.model);
      Simulation sim(sc.model, s);
      sim.run_until(s, 6.5);
      double sum2 = 0.0, fastest = 0.0;
      int n = 0;
      while (s.t_s < 7.5 - 0.5 * sc.model.dt_s) {
        sim.step(s);
        const double v = s.bv.col(0).norm();
        sum2 += v * v;
        fastest = std::max(fastest, v);
        ++n;
      }
      const double rms = std::sqrt(sum2 / n);
      EXPECT_LT(rms, 1e-3) << integrator_name(integ) << ", " << c.where << ": RMS speed " << rms << " m/s";
      EXPECT_LT(fastest, 2e-3) << integrator_name(integ) << ", " << c.where << ": up to " << fastest << " m/s";
    }
}

}  // namespace
}  // namespace swish
