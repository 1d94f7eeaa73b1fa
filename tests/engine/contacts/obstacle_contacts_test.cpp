// Balls and knots against the static obstacles, under every integrator,
// against closed forms: at rest on a box, a sphere and a plane; rolling down
// a tilted plane at 5/7 g sin(theta) and sliding at g (sin - mu cos); a net
// hanging over a mesh box's edge, at rest on it and never in it.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "engine/simulation.hpp"
#include "engine/state.hpp"
#include "scene/scene_loader.hpp"

namespace swish {
namespace {

const char* const kIntegrators[] = {"explicit_euler", "symplectic_euler", "midpoint", "rk4",
                                    "implicit_euler", "local_global"};

// A scene whose own net is out of the way (pinned whole, far off).
std::string scene(const std::string& integrator, const std::string& more) {
  return "[simulation]\nintegrator = \"" + integrator +
         "\"\ndt_s = 0.001\n[world]\nground_y_m = -50.0\n[net]\nshape = \"flat\"\norigin_m = [60.0, 0.0, 60.0]\n"
         "size_m = [1.0, 1.0]\npoints = [2, 2]\npins = [\"border\"]\n" +
         more;
}

State run(const Scene& sc, double seconds) {
  State s = initial_state(sc.model);
  Simulation sim(sc.model, s);
  sim.run_until(s, seconds);
  return s;
}

TEST(ObstacleContacts, ABallComesToRestOnABoxASphereAndAPlane) {
  const std::string ball = "[[throws]]\nposition_m = [0.0, 1.5, 0.0]\nradius_m = 0.2\nmass_kg = 0.5\n";
  const std::string obstacles[] = {
      "[[obstacles]]\nshape = \"box\"\ncenter_m = [0.0, 0.5, 0.0]\nsize_m = [2.0, 1.0, 2.0]\n",
      "[[obstacles]]\nshape = \"sphere\"\ncenter_m = [0.0, 0.0, 0.0]\nradius_m = 1.0\n",
      "[[obstacles]]\nshape = \"plane\"\npoint_m = [0.0, 1.0, 0.0]\nnormal = [0.0, 2.0, 0.0]\n",
  };
  for (const char* integrator : kIntegrators)
    for (const std::string& o : obstacles) {
      SCOPED_TRACE(std::string(integrator) + ": " + o);
      const Scene sc = load_scene_text(scene(integrator, o + ball), "rest.toml");
      ASSERT_TRUE(sc.model.has(Effect::kBallObstacle));
      const State s = run(sc, 3.0);
      // Resting on its top at y = 1, within the contact tolerance (as on the ground).
      EXPECT_GE(s.bx(1, 0), 1.2 - 1e-9);
      EXPECT_LE(s.bx(1, 0), 1.2 + sc.model.epsilon_m);
      EXPECT_NEAR(s.bx(0, 0), 0.0, 1e-6);
      EXPECT_LT(s.bv.col(0).norm(), 1e-3);
    }
}

// On a 30 degree slope through the origin, the ball placed touching it:
// its speed along the slope grows at a = 5/7 g sin(theta) rolling (spin
// on, friction enough: mu >= 2/7 tan(theta)), or g (sin - mu cos) sliding.
TEST(ObstacleContacts, ABallRollsAndSlidesDownATiltedPlane) {
  const double theta = std::numbers::pi / 6, g = 9.8, r = 0.1;
  const Eigen::Vector3d n(std::sin(theta), std::cos(theta), 0.0), down(std::cos(theta), -std::sin(theta), 0.0);
  struct Case {
    bool spin;
    double mu, a;
  };
  const Case cases[] = {{true, 0.5, 5.0 / 7.0 * g * std::sin(theta)},
                        {false, 0.1, g * (std::sin(theta) - 0.1 * std::cos(theta))}};
  for (const char* integrator : kIntegrators)
    for (const Case& c : cases) {
      SCOPED_TRACE(std::string(integrator) + (c.spin ? " rolling" : " sliding"));
      std::ostringstream o;
      o.precision(17);
      o << "[effects]\nball_spin = " << (c.spin ? "true" : "false") << "\n[[obstacles]]\nshape = \"plane\"\n"
        << "point_m = [0.0, 0.0, 0.0]\nnormal = [" << n.x() << ", " << n.y() << ", 0.0]\nfriction = " << c.mu
        << "\n[[throws]]\nposition_m = [" << r * n.x() << ", " << r * n.y() << ", 0.0]\nradius_m = " << r
        << "\nmass_kg = 0.5\n";
      const Scene sc = load_scene_text(scene(integrator, o.str()), "slope.toml");
      const double v1 = run(sc, 0.2).bv.col(0).dot(down), v2 = run(sc, 0.7).bv.col(0).dot(down);
      EXPECT_NEAR((v2 - v1) / 0.5, c.a, 0.01 * c.a);
      const State end = run(sc, 0.7);
      EXPECT_NEAR(end.bx.col(0).dot(n), r, 2e-3);  // on the slope, not in it or off it
    }
}

// A soft net pinned along one end hangs over a box made of triangles: it
// lies on the box's near top edge and across its top, its far end hanging
// down the far side, at rest, and no knot of it inside the box.
TEST(ObstacleContacts, ANetHangsOverAMeshBoxsEdge) {
  const std::string dir = ::testing::TempDir();
  const std::string obj = dir + "/swish_box_obstacle.obj";
  std::ofstream(obj) << "v -0.25 0 -0.25\nv 0.25 0 -0.25\nv 0.25 0 0.25\nv -0.25 0 0.25\n"
                        "v -0.25 0.5 -0.25\nv 0.25 0.5 -0.25\nv 0.25 0.5 0.25\nv -0.25 0.5 0.25\n"
                        "f 1 2 3\nf 1 3 4\nf 5 7 6\nf 5 8 7\nf 1 5 6\nf 1 6 2\nf 2 6 7\nf 2 7 3\n"
                        "f 3 7 8\nf 3 8 4\nf 4 8 5\nf 4 5 1\n";
  for (const char* integrator : kIntegrators) {
    SCOPED_TRACE(integrator);
    const std::string text =
        "[simulation]\nintegrator = \"" + std::string(integrator) +
        "\"\ndt_s = 0.0004\n[effects]\nair_drag = true\n[world]\nground_y_m = -5.0\nair_drag_n_s_m = 0.05\n"
        "[net]\nshape = \"flat\"\norigin_m = [0.0, 0.6, 0.0]\nsize_m = [1.2, 0.3]\npoints = [13, 4]\n"
        "pins = [\"edge_x-\"]\nparticle_mass_kg = 0.01\n"
        "[net.structural]\nstiffness_n_m = 200.0\ndamper_n_s_m = 0.1\n[net.shear]\nstiffness_n_m = 50.0\n"
        "damper_n_s_m = 0.05\n[net.bending]\nstiffness_n_m = 5.0\ndamper_n_s_m = 0.01\n[frame]\nradius_m = 0.0\n"
        "[[obstacles]]\nshape = \"mesh\"\nmesh = \"" +
        obj + "\"\nfriction = 0.6\n";
    const Scene sc = load_scene_text(text, "hang.toml");
    ASSERT_TRUE(sc.model.has(Effect::kNetObstacle));
    ASSERT_TRUE(sc.model.obstacles[0].mesh->closed());
    const State s = run(sc, 3.0);
    double fastest = 0.0, edge_gap = 1e9;
    for (Eigen::Index p = 0; p < s.x.cols(); ++p) {
      fastest = std::max(fastest, s.v.col(p).norm());
      const bool in = std::abs(s.x(0, p)) < 0.25 && std::abs(s.x(2, p)) < 0.25 && s.x(1, p) > 0.0;
      if (in) {
        EXPECT_GE(s.x(1, p), 0.5 - 1e-9) << "knot " << p << " in the box";
      }
      // The knots at the near edge lie on it.
      if (std::abs(s.x(0, p) + 0.25) < 0.05) edge_gap = std::min(edge_gap, s.x(1, p) - 0.5);
    }
    EXPECT_LT(fastest, 0.01);
    EXPECT_GE(edge_gap, -1e-9);
    EXPECT_LE(edge_gap, 2 * sc.model.epsilon_m);
    EXPECT_LT(s.x(1, s.x.cols() - 1), 0.3);  // the far end hangs down the far side
    EXPECT_GT(s.x(0, s.x.cols() - 1), 0.25);
  }
}

}  // namespace
}  // namespace swish
