// Shots: a throw from a point at a target, its launch solved when the scene
// loads, against the flight the engine then simulates; the seeded shots
// rule; what cannot be shot is a located error.

#include <gtest/gtest.h>

#include <cmath>

#include "engine/simulation.hpp"
#include "engine/state.hpp"
#include "engine/thrower.hpp"
#include "scene/scene_loader.hpp"
#include "tests/scene/scene_errors.hpp"

namespace swish {
namespace {

// A net far off to one side, so that the ball flies free; the integrator
// and the throws are the test's.
std::string scene(const std::string& integrator, const std::string& more) {
  return "[simulation]\nintegrator = \"" + integrator +
         "\"\ndt_s = 0.0005\n[net]\nshape = \"flat\"\norigin_m = [40.0, 0.5, 40.0]\nsize_m = [1.0, 1.0]\npoints = "
         "[3, 3]\n" +
         more;
}

using test::error_of;

// The ball's centre at time t of a run, and the highest it got.
struct Flight {
  Eigen::Vector3d at;
  double top = -1e300;
};
Flight fly(const Scene& sc, double t) {
  State s = initial_state(sc.model);
  Simulation sim(sc.model, s);
  Flight f;
  while (s.t_s < t - 1e-9) {
    sim.step(s);
    if (s.bx.cols()) f.top = std::max(f.top, s.bx(1, 0));
  }
  f.at = s.bx.col(0);
  return f;
}

// A free throw's shot: from 4.2 m in front of the rim, peaking at 4.2 m,
// through the rim's centre; the closed-form flight time, and the simulated
// ball passes there then, at its apex on the way, under RK4 and implicit
// Euler; with drag on (solved in closed form too) and with a flight time.
TEST(Shots, AShotPassesThroughItsTargetAtItsApex) {
  const Eigen::Vector3d from(-4.2, 2.1, 0.3), target(0.0, 3.05, 0.0);
  const double apex = 4.2, g = 9.8;
  const double t = std::sqrt(2 * (apex - from.y()) / g) + std::sqrt(2 * (apex - target.y()) / g);
  const std::string shot = "[[throws]]\nfrom_m = [-4.2, 2.1, 0.3]\ntarget_m = [0.0, 3.05, 0.0]\napex_m = 4.2\n";
  for (const char* integrator : {"rk4", "implicit_euler"}) {
    SCOPED_TRACE(integrator);
    const Scene sc = load_scene_text(scene(integrator, shot), "shot.toml");
    ASSERT_EQ(sc.model.throws.size(), 1u);
    const Flight f = fly(sc, t);
    EXPECT_LT((f.at - target).norm(), 5e-3);
    EXPECT_NEAR(f.top, apex, 5e-3);
    ASSERT_EQ(sc.shot_notes.size(), 1u);
    EXPECT_NE(sc.shot_notes[0].find("passes through it"), std::string::npos) << sc.shot_notes[0];
  }
  const Scene drag = load_scene_text(
      scene("rk4", "[effects]\nair_drag = true\n[world]\nair_drag_n_s_m = 0.05\n" + std::string(shot)), "drag.toml");
  EXPECT_LT((fly(drag, t).at - target).norm(), 5e-3);
  const Scene timed = load_scene_text(
      scene("rk4", "[[throws]]\nfrom_m = [-4.2, 2.1, 0.3]\ntarget_m = [0.0, 3.05, 0.0]\nflight_s = 0.8\n"), "t.toml");
  EXPECT_LT((fly(timed, 0.8).at - target).norm(), 5e-3);
}

// Magnus lift bends a spinning shot off its target; check says by how much,
// and that is how far the simulated ball misses.
TEST(Shots, MagnusLiftIsReportedAsAMiss) {
  const Scene sc = load_scene_text(
      scene("rk4",
            "[effects]\nmagnus = true\nball_spin = true\n[magnus]\ncoefficient_kg = 0.002\n[[throws]]\nfrom_m = "
            "[-4.2, 2.1, 0.3]\ntarget_m = [0.0, 3.05, 0.0]\napex_m = 4.2\nspin_rad_s = [0.0, 0.0, 30.0]\nradius_m = "
            "0.12\nmass_kg = 0.62\n"),
      "magnus.toml");
  ASSERT_EQ(sc.shot_notes.size(), 1u);
  const std::string& note = sc.shot_notes[0];
  const std::size_t at = note.find("misses it by ");
  ASSERT_NE(at, std::string::npos) << note;
  const double said = std::stod(note.substr(at + 13));
  const double t = std::sqrt(2 * (4.2 - 2.1) / 9.8) + std::sqrt(2 * (4.2 - 3.05) / 9.8);
  const double missed = (fly(sc, t).at - Eigen::Vector3d(0.0, 3.05, 0.0)).norm();
  EXPECT_GT(said, 0.05);
  EXPECT_NEAR(said, missed, 0.05 * missed);
}

// The shots rule: starts drawn in the box, each solved through the target.
TEST(Shots, SeededShotsStartInTheirBoxAndAreSolved) {
  const Scene sc = load_scene_text(
      scene("rk4",
            "[thrower]\nrule = \"shots\"\ncount = 20\nseed = 4\nfrom_min_m = [-5.0, 1.8, -1.0]\nfrom_max_m = "
            "[-4.0, 2.4, 1.0]\ntarget_m = [0.0, 3.05, 0.0]\napex_above_rim_m = 1.0\n"),
      "seeded.toml");
  ASSERT_EQ(sc.model.throws.size(), 20u);
  ThrowerSpec spec;
  spec.target_m = {0.0, 3.05, 0.0};
  spec.apex_above_target_m = 1.0;
  double spread = 0.0;
  for (const Throw& th : sc.model.throws) {
    EXPECT_TRUE((th.position_m.array() >= Eigen::Array3d(-5.0, 1.8, -1.0)).all());
    EXPECT_TRUE((th.position_m.array() <= Eigen::Array3d(-4.0, 2.4, 1.0)).all());
    const double t = aimed_flight_s(spec, th.position_m);
    EXPECT_LT((th.position_m + th.velocity_m_s * t + 0.5 * spec.gravity_m_s2 * t * t - spec.target_m).norm(), 1e-9);
    spread = std::max(spread, (th.position_m - sc.model.throws[0].position_m).norm());
  }
  EXPECT_GT(spread, 0.5);
  ASSERT_EQ(sc.shot_notes.size(), 1u);
  EXPECT_EQ(sc.shot_notes[0], "thrower: 20 solved throws; each passes through its target");
}

// What cannot be shot: each a located error.
TEST(Shots, ImpossibleShotsAreLocatedErrors) {
  auto shot = [](const std::string& keys) { return scene("rk4", "[[throws]]\n" + keys); };
  const std::string from = "from_m = [-4.0, 2.0, 0.0]\n", target = "target_m = [0.0, 3.05, 0.0]\n";
  auto expect = [](const std::string& text, const std::string& part) {
    const std::string e = error_of(text);
    EXPECT_NE(e.find(part), std::string::npos) << e;
  };
  expect(shot(from + target + "apex_m = 2.5\n"),
         "scene.toml:12:10: throws.0.apex_m: apex_m 2.5 m is below the shot's target at y 3.05 m");
  expect(shot(from + target + "apex_m = 1.5\n"), "apex_m 1.5 m is below the shot's start at y 2 m");
  expect(shot(from + target), "a shot needs apex_m or flight_s");
  expect(shot(from + target + "apex_m = 4.0\nflight_s = 1.0\n"), "a shot needs apex_m or flight_s");
  expect(shot(from + "apex_m = 4.0\n"), "a shot needs from_m and target_m");
  expect(shot(from + target + "apex_m = 4.0\nvelocity_m_s = [1, 2, 3]\n"), "has its velocity_m_s solved");
  expect(shot(from + target + "flight_s = -1.0\n"), "throws.0.flight_s: must be positive");
  expect("[effects]\ngravity = false\n" + shot(from + target + "apex_m = 4.0\n"), "only under gravity");
  EXPECT_EQ(error_of(shot(from + target + "apex_m = 4.0\n")), "(no error)");
}

}  // namespace
}  // namespace swish
