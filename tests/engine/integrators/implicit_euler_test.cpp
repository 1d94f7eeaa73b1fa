// Implicit Euler against its own closed form on a linear spring, and its
// halving of a step that would move the net too far for the springs'
// linearisation (issue 12): a halved step is exactly two half
// steps, it keeps the energy from growing where the once-linearised step
// gains it, it holds a ball on knots fifty times lighter at any step, and
// ordinary scenes rarely or never halve.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "engine/contacts/net_passage.hpp"
#include "engine/energy.hpp"
#include "engine/integrators/integrators.hpp"
#include "engine/monitor.hpp"
#include "engine/profile.hpp"
#include "engine/simulation.hpp"
#include "scene/scene_loader.hpp"
#include "tests/engine/test_models.hpp"

namespace swish {
namespace {

// A knot on a damped spring, moving along it: the spring is linear there,
// so one linearised solve is the implicit Euler step exactly, the
// recurrence v' = (v - h k/m x) / (1 + h c/m + h^2 k/m), x' = x + h v'.
// The run follows it to 1e-8 of the amplitude over 200 steps (the CG's
// tolerance, accumulated), and lands far from the exact solution (which it
// damps more): it is the method's own answer.
TEST(ImplicitEuler, FollowsItsRecurrenceOnALinearSpring) {
  const double mass = 0.5, k = 400.0, c = 2.0, rest = 1.0, x0 = 0.05, h = 0.01;
  Model m = test::one_spring(mass, k, c, rest, x0);
  m.integrator = Integrator::kImplicitEuler;
  m.dt_s = h;
  m.cg_tolerance = 1e-12;
  m.monitor.enabled = false;
  State s = initial_state(m);
  Simulation sim(m, s);
  double x = x0, v = 0.0, worst = 0.0;
  for (int n = 0; n < 200; ++n) {
    sim.step(s);
    v = (v - h * k / mass * x) / (1.0 + h * c / mass + h * h * k / mass);
    x += h * v;
    worst = std::max(worst, std::abs(s.x(0, 1) - rest - x));
    ASSERT_NEAR(s.x(1, 1), 0.0, 1e-15);
  }
  EXPECT_LT(worst, 1e-8 * x0);
  // After 2 s the exact amplitude is still x0 e^(-c t / 2m) = 0.02 x0; the
  // method damps by (1 + h^2 k/m)^(-1/2) a step on top.
  EXPECT_LT(std::sqrt(x * x + v * v * mass / k), 1e-3 * x0);
}

// A 1 kg knot on a 0.1 m spring to a pinned anchor, flung across the spring
// at 10 m/s: at dt 10 ms one step moves it a whole rest length sideways,
// where the linearised spring (no stiffness across it at rest) knows nothing
// of the pull that builds up.
Model flung_knot() {
  Model m = test::one_spring(1.0, 1000.0, 0.0, 0.1, 0.0);
  m.integrator = Integrator::kImplicitEuler;
  return m;
}

State flung_state(const Model& m) {
  State s = initial_state(m);
  s.v(1, 1) = 10.0;
  return s;
}

TEST(ImplicitSplit, AHalvedStepIsTwoHalfSteps) {
  const Model m = flung_knot();
  const double h = 0.01;
  State whole = flung_state(m), halves = flung_state(m);
  ImplicitBuffers bw, bh;
  Profile pw, ph;
  implicit_euler(m, whole, h, bw, pw);
  implicit_euler(m, halves, 0.5 * h, bh, ph);
  implicit_euler(m, halves, 0.5 * h, bh, ph);
  EXPECT_GT(pw.split_steps, 0);
  EXPECT_EQ(whole.x, halves.x);
  EXPECT_EQ(whole.v, halves.v);
}

TEST(ImplicitSplit, TheFlungKnotNeverGainsEnergy) {
  // Linearised once per step, backward Euler here would feed the knot
  // energy (the spring's pull across it appears only after the step); with
  // the steps halved, over 0.5 s at dt 10, 20 and 50 ms the energy never
  // rises above what it started with, by more than 0.1%.
  const Model m = flung_knot();
  for (double h : {0.01, 0.02, 0.05}) {
    State s = flung_state(m);
    ImplicitBuffers b;
    Profile prof;
    const double start = energy(m, s).total();
    double most = start;
    for (int i = 0; i < static_cast<int>(0.5 / h + 0.5); ++i) {
      implicit_euler(m, s, h, b, prof);
      most = std::max(most, energy(m, s).total());
    }
    EXPECT_LE(most, 1.001 * start) << "dt " << h;
    EXPECT_GT(prof.split_steps, 0) << "dt " << h;
    EXPECT_TRUE(s.x.allFinite());
  }
}

// The flat net with knots of 0.02 kg (structural 4000 N/m, damper
// 40 N s/m), a 1 kg ball at 200 m/s: fifty times the knots' mass, two
// metres per step at dt 10 ms.
Scene light_net(double dt, double radius, double angle_deg, double aim_x, double aim_z) {
  // Aimed at (aim_x, 1, aim_z) on the net, from 2 m back along the throw.
  const double sn = std::sin(angle_deg * M_PI / 180.0), c = std::cos(angle_deg * M_PI / 180.0);
  const auto num = [](double v) { return std::to_string(v); };
  const std::string throws = "throws=[{time_s=0.0,position_m=[" + num(aim_x - 2.0 * sn) + "," +
                             num(1.0 + radius + 2.0 * c) + "," + num(aim_z) + "],velocity_m_s=[" + num(200.0 * sn) +
                             "," + num(-200.0 * c) + ",0.0],radius_m=" + num(radius) + ",mass_kg=1.0}]";
  return load_scene(std::string(SWISH_SOURCE_DIR) + "/tests/engine/data/flatnet.toml",
                    {"simulation.integrator=implicit_euler", "simulation.dt_s=" + num(dt), "net.particle_mass_kg=0.02",
                     "net.structural.stiffness_n_m=4000", "net.structural.damper_n_s_m=40", throws});
}

TEST(ImplicitSplit, AHeavyFastBallStaysOnItsSideOfALightNet) {
  // At a knot, a string's middle and a cell's centre.
  const double aims[3][2] = {{0.0, 0.0}, {0.1, 0.0}, {0.1, 0.1}};
  for (double dt : {0.004, 0.01, 1.0 / 60.0})
    for (double radius : {0.02, 0.05, 0.1})
      for (double angle : {0.0, 45.0})
        for (const auto& aim : aims) {
          const Scene sc = light_net(dt, radius, angle, aim[0], aim[1]);
          const Model& m = sc.model;
          State s = initial_state(m);
          Simulation sim(m, s);
          PassageWatch watch(m);
          watch.look(s);
          const std::string what = "dt " + std::to_string(dt) + " r " + std::to_string(radius) + " at " +
                                   std::to_string(angle) + " deg, aimed at x " + std::to_string(aim[0]) + " z " +
                                   std::to_string(aim[1]);
          try {
            while (s.t_s < 0.5 - 0.5 * dt) {
              sim.step(s);
              watch.look(s);
            }
          } catch (const InstabilityError& e) {
            ADD_FAILURE() << what << ": " << e.what();
          }
          EXPECT_TRUE(watch.all().empty()) << what << ": through at t = " << watch.all().front().t_s << " s";
          EXPECT_GT(sim.profile().split_steps, 0) << what;
        }
}

TEST(ImplicitSplit, OrdinaryScenesRarelyHalve) {
  // The basket at 4 ms through its first landing never halves a step: no
  // step moves a spring's ends by 0.3 of its length. At 1/60 s it halves 3
  // of 150 as the ball lands; the peer net (a 1 kg ball landing on knots of
  // 0.12 g, 16 mm apart) 2 in its first 0.7 s, 76 of 3000 steps over 3 s:
  // fewer than 1 step in 20.
  for (double dt : {0.004, 1.0 / 60.0}) {
    const Scene sc = load_scene(std::string(SWISH_SOURCE_DIR) + "/scenes/basket.toml",
                                {"simulation.integrator=implicit_euler", "simulation.dt_s=" + std::to_string(dt)});
    State s = initial_state(sc.model);
    Simulation sim(sc.model, s);
    sim.run_until(s, 2.5);
    if (dt < 0.005) {
      EXPECT_EQ(sim.profile().split_steps, 0) << "basket at dt " << dt;
    }
    EXPECT_LT(sim.profile().split_steps, s.steps / 20) << "basket at dt " << dt;
  }
  const Scene sc = load_scene(std::string(SWISH_SOURCE_DIR) + "/scenes/peer_net.toml", {});
  State s = initial_state(sc.model);
  Simulation sim(sc.model, s);
  sim.run_until(s, 0.7);
  EXPECT_LT(sim.profile().split_steps, s.steps / 20) << "peer net";
}

}  // namespace
}  // namespace swish

namespace swish {
namespace {

// Friction's reaction on the net goes to knots with their mobility over the
// step (a light knot on stiff springs moves as a heavy one), so friction
// takes energy and never gives it. On the peer net with spin, a 1 kg and a
// 5 kg ball, dropped straight and thrown in sliding and spinning, never
// raise the scene's energy above what it had once the ball was in: with the
// free knots' inverse mass, the straight drop gained 7.5 J of 20.3 in 0.37 s.
TEST(ImplicitFriction, ABallOnAStiffFineNetGainsNoEnergy) {
  struct Case {
    const char* mass;
    const char* velocity;
    const char* spin;
  };
  for (const Case& c : {Case{"1.0", "[0.0,0.0,0.0]", "[0.0,0.0,0.0]"}, Case{"5.0", "[0.0,0.0,0.0]", "[0.0,0.0,0.0]"},
                        Case{"1.0", "[0.6,-1.0,0.3]", "[0.0,30.0,20.0]"}}) {
    const Scene sc =
        load_scene(std::string(SWISH_SOURCE_DIR) + "/scenes/peer_net.toml",
                   {"net.points=[40,40]", "effects.ball_spin=true", std::string("balls.mass_kg=") + c.mass,
                    std::string("throws.0.velocity_m_s=") + c.velocity, std::string("throws.0.spin_rad_s=") + c.spin});
    const Model& m = sc.model;
    ASSERT_TRUE(m.has(Effect::kBallSpin));
    State s = initial_state(m);
    Simulation sim(m, s);
    while (s.n_balls() == 0) sim.step(s);
    const double start = energy(m, s).total();
    double highest = start;
    double lowest_y = s.bx(1, 0);
    while (s.t_s < 1.2) {
      sim.step(s);
      highest = std::max(highest, energy(m, s).total());
      lowest_y = std::min(lowest_y, s.bx(1, 0));
    }
    EXPECT_LE(highest, start + 1e-9 * std::abs(start))
        << c.mass << " kg, thrown at " << c.velocity << " m/s, spin " << c.spin << ": rose " << highest - start << " J";
    EXPECT_LT(lowest_y - m.throws[0].radius_m, 1.0) << c.mass << " kg: the ball reached the net";
    EXPECT_GT(lowest_y, 0.8) << c.mass << " kg: and did not go through it";
  }
}

}  // namespace
}  // namespace swish

namespace swish {
namespace {

// A ball no contact holds is a row of the system of its own: it falls at g
// exactly, however loose the CG that solves the net beside it (the peer
// net's 1e-3 and 10 iterations once left a 5 kg ball falling at 9.80 to
// 9.90 m/s^2, gaining energy in flight).
TEST(ImplicitEuler, ABallInFlightFallsAtExactlyG) {
  for (const char* mass : {"1.0", "5.0"}) {
    const Scene sc = load_scene(
        std::string(SWISH_SOURCE_DIR) + "/scenes/peer_net.toml",
        {"net.points=[24,24]", std::string("balls.mass_kg=") + mass, "throws.0.velocity_m_s=[0.3,0.5,-0.2]"});
    const Model& m = sc.model;
    ASSERT_EQ(m.integrator, Integrator::kImplicitEuler);
    State s = initial_state(m);
    Simulation sim(m, s);
    sim.step(s);
    ASSERT_EQ(s.n_balls(), 1);
    const double h = m.dt_s;
    for (int k = 0; k < 150; ++k) {
      const Eigen::Vector3d v = s.bv.col(0), x = s.bx.col(0);
      sim.step(s);
      const Eigen::Vector3d v_next = v + h * m.gravity_m_s2;
      ASSERT_LT((s.bv.col(0) - v_next).norm(), 1e-12) << mass << " kg, step " << k;
      ASSERT_LT((s.bx.col(0) - (x + h * v_next)).norm(), 1e-12) << mass << " kg, step " << k;
    }
    EXPECT_GT(s.bx(1, 0) - m.throws[0].radius_m, 1.0) << "still in flight";
  }
}

}  // namespace
}  // namespace swish
