// The [net] table's shapes end to end: a mesh file against the flat net it
// draws (same motion, bit for bit), in two formats and any vertex order;
// the round shapes and pins by selector from TOML; every mesh fault a
// located error.

#include "scene/net_reader.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "engine/simulation.hpp"
#include "engine/state.hpp"
#include "tests/scene/scene_errors.hpp"

namespace swish {
namespace {

namespace fs = std::filesystem;

// A folder of its own for each test's files, removed after.
struct Folder {
  fs::path path;
  Folder() {
    std::string t = (fs::temp_directory_path() / "swish_net_reader_XXXXXX").string();
    if (!mkdtemp(t.data())) throw std::runtime_error("mkdtemp failed");
    path = t;
  }
  ~Folder() { fs::remove_all(path); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(path / name) << text;
    return (path / name).string();
  }
};

using test::error_of;

// The flat net of kFlat below: 9 x 5 knots a quarter metre apart, whose
// every coordinate a float holds exactly (assimp reads single precision),
// and the flat net's own arithmetic gives exactly (u / 8, v / 4).
const char* kFlat = R"([simulation]
integrator = "INTEGRATOR"
dt_s = 0.0005
[world]
ground_y_m = 0.0
[net]
shape = "flat"
origin_m = [0.0, 1.0, 0.0]
size_m = [2.0, 1.0]
points = [9, 5]
pins = ["corners"]
[[throws]]
time_s = 0.0
position_m = [0.3, 1.6, -0.2]
velocity_m_s = [0.0, -2.0, 0.0]
radius_m = 0.2
)";

// The same net from a mesh file: its corners pinned by index.
std::string mesh_scene(const std::string& integrator, const std::string& file) {
  std::string s = kFlat;
  s.replace(s.find("INTEGRATOR"), 10, integrator);
  const std::size_t a = s.find("shape = \"flat\"");
  const std::size_t b = s.find("[[throws]]");
  return s.substr(0, a) + "shape = \"mesh\"\nmesh = \"" + file + "\"\npins = []\npin_knots = [0, 4, 40, 44]\n" +
         s.substr(b);
}

std::string flat_scene(const std::string& integrator) {
  std::string s = kFlat;
  return s.replace(s.find("INTEGRATOR"), 10, integrator);
}

// The flat net's grid as OBJ and as ASCII PLY quads, its vertices in the
// flat net's order or shuffled.
std::vector<Eigen::Vector3d> grid_points() {
  std::vector<Eigen::Vector3d> p;
  for (int u = 0; u < 9; ++u)
    for (int v = 0; v < 5; ++v) p.emplace_back(-1.0 + 0.25 * u, 1.0, -0.5 + 0.25 * v);
  return p;
}
std::vector<std::array<int, 4>> grid_quads(const std::vector<int>& slot) {
  std::vector<std::array<int, 4>> q;
  for (int u = 0; u < 8; ++u)
    for (int v = 0; v < 4; ++v)
      q.push_back({slot[u * 5 + v], slot[(u + 1) * 5 + v], slot[(u + 1) * 5 + v + 1], slot[u * 5 + v + 1]});
  return q;
}
std::string obj(const std::vector<int>& slot) {
  const std::vector<Eigen::Vector3d> p = grid_points();
  std::vector<Eigen::Vector3d> placed(p.size());
  for (std::size_t k = 0; k < p.size(); ++k) placed[static_cast<std::size_t>(slot[k])] = p[k];
  std::ostringstream o;
  for (const auto& x : placed) o << "v " << x.x() << " " << x.y() << " " << x.z() << "\n";
  for (const auto& f : grid_quads(slot))
    o << "f " << f[0] + 1 << " " << f[1] + 1 << " " << f[2] + 1 << " " << f[3] + 1 << "\n";
  return o.str();
}
std::string ply() {
  const std::vector<Eigen::Vector3d> p = grid_points();
  std::vector<int> slot(p.size());
  std::iota(slot.begin(), slot.end(), 0);
  const auto q = grid_quads(slot);
  std::ostringstream o;
  o << "ply\nformat ascii 1.0\nelement vertex " << p.size()
    << "\nproperty float x\nproperty float y\nproperty float z\n"
    << "element face " << q.size() << "\nproperty list uchar int vertex_indices\nend_header\n";
  for (const auto& x : p) o << x.x() << " " << x.y() << " " << x.z() << "\n";
  for (const auto& f : q) o << "4 " << f[0] << " " << f[1] << " " << f[2] << " " << f[3] << "\n";
  return o.str();
}

Eigen::Matrix3Xd run(const Scene& sc, double seconds) {
  State s = initial_state(sc.model);
  Simulation sim(sc.model, s);
  sim.run_until(s, seconds);
  Eigen::Matrix3Xd out(3, s.x.cols() + s.bx.cols());
  out << s.x, s.bx;
  return out;
}

// A quad mesh of the flat net's grid moves as the flat net does, bit for
// bit, under every integrator with a ball on it: from OBJ in the flat
// net's vertex order, OBJ shuffled, and PLY.
TEST(NetReader, AMeshOfTheFlatGridMovesAsTheFlatNet) {
  Folder dir;
  std::vector<int> order(45), shuffled(45);
  std::iota(order.begin(), order.end(), 0);
  shuffled = order;
  std::shuffle(shuffled.begin(), shuffled.end(), std::mt19937(3));
  const std::string files[] = {dir.write("grid.obj", obj(order)), dir.write("shuffled.obj", obj(shuffled)),
                               dir.write("grid.ply", ply())};
  for (const char* integrator :
       {"explicit_euler", "symplectic_euler", "midpoint", "rk4", "implicit_euler", "local_global"}) {
    SCOPED_TRACE(integrator);
    const Scene flat = load_scene_text(flat_scene(integrator), "flat.toml");
    const Eigen::Matrix3Xd want = run(flat, 0.3);
    for (const std::string& file : files) {
      SCOPED_TRACE(file);
      const Scene mesh = load_scene_text(mesh_scene(integrator, file), "mesh.toml");
      ASSERT_EQ(mesh.model.n_particles(), 45u);
      EXPECT_EQ(mesh.model.rest_position_m, flat.model.rest_position_m);
      EXPECT_EQ(mesh.model.pinned, flat.model.pinned);
      for (int k = 0; k < kSpringKinds; ++k) {
        EXPECT_EQ(mesh.model.springs[k].i, flat.model.springs[k].i);
        EXPECT_EQ(mesh.model.springs[k].j, flat.model.springs[k].j);
        EXPECT_EQ(mesh.model.springs[k].rest_m, flat.model.springs[k].rest_m);
      }
      EXPECT_EQ(mesh.model.surface, flat.model.surface);
      const Eigen::Matrix3Xd got = run(mesh, 0.3);
      EXPECT_EQ(got, want);                                     // every coordinate of every knot and ball, bit for bit
      EXPECT_NE(got.leftCols(45), flat.model.rest_position_m);  // it moved
    }
  }
}

// Placement: scale, then turns about x, y, z, then the move; a mesh in
// centimetres lying in Blender's x-y plane stands in swish's x-z plane.
TEST(NetReader, AMeshIsScaledTurnedAndMoved) {
  Folder dir;
  const std::string file = dir.write("cm.obj", "v 0 0 0\nv 100 0 0\nv 100 50 0\nv 0 50 0\nf 1 2 3 4\n");
  const Scene s = load_scene_text(std::string("[net]\nshape = \"mesh\"\nmesh = \"") + file +
                                      "\"\nmesh_scale = 0.01\nmesh_rotation_deg = [-90, 0, 0]\n"
                                      "mesh_translation_m = [1, 2, 3]\npins = [\"border\"]\n",
                                  "scene.toml");
  const Eigen::Matrix3Xd& x = s.model.rest_position_m;
  ASSERT_EQ(x.cols(), 4);
  for (Eigen::Index k = 0; k < 4; ++k) EXPECT_NEAR(x(1, k), 2.0, 1e-12);
  EXPECT_NEAR(x.row(0).maxCoeff(), 2.0, 1e-12);
  EXPECT_NEAR(x.row(2).minCoeff(), 2.5, 1e-12);  // +y up in the file is -z here after -90 about x
  EXPECT_NEAR(x.row(2).maxCoeff(), 3.0, 1e-12);
  EXPECT_EQ(s.model.n_pinned(), 4u);
}

// The round shapes from TOML, pins by set and selector, counted for check.
TEST(NetReader, RoundShapesAndSelectorsFromTheScene) {
  const Scene hoop = load_scene_text(R"([net]
shape = "cylinder"
origin_m = [0.0, 3.05, 0.0]
radius_m = 0.2285
bottom_radius_m = 0.15
length_m = 0.42
points = [12, 6]
pin_knots = [60, 61]
[[net.pin_boxes]]
min_m = [0.2, 2.0, -1.0]
max_m = [1.0, 4.0, 1.0]
[[net.pin_nearest]]
point_m = [0.16, 2.63, 0.05]
count = 2
)",
                                     "hoop.toml");
  EXPECT_EQ(hoop.model.n_particles(), 72u);
  ASSERT_EQ(hoop.pin_counts.size(), 4u);
  EXPECT_EQ(hoop.pin_counts[0], (std::pair<std::string, std::size_t>{"\"top\"", 12}));
  EXPECT_EQ(hoop.pin_counts[1], (std::pair<std::string, std::size_t>{"pin_knots", 2}));
  EXPECT_EQ(hoop.pin_counts[2].first, "pin_boxes[0]");
  EXPECT_EQ(hoop.pin_counts[2].second, 2u);  // knot 0 of the two rings wider than 0.2 m
  EXPECT_EQ(hoop.pin_counts[3], (std::pair<std::string, std::size_t>{"pin_nearest[0]", 2}));
  // The rim, and the bottom ring's edge 60-61 (the two nearest to the point
  // are 60 and 61 too).
  EXPECT_EQ(hoop.model.capsules.size(), 12u + 1u);
  EXPECT_EQ(hoop.model.n_pinned(), 12u + 2u + 1u);
  const Scene disc =
      load_scene_text("[net]\nshape = \"disc\"\nradius_m = 1.5\nlayout = \"grid\"\npoints = [13]\n", "disc.toml");
  EXPECT_GT(disc.model.n_pinned(), 20u);
  EXPECT_EQ(disc.pin_counts[0].first, "\"border\"");
}

// Every fault of a mesh net, located at its key, nothing run.
TEST(NetReader, MeshFaultsAreLocatedErrors) {
  Folder dir;
  auto scene = [&](const std::string& file, const std::string& more = "") {
    return "[net]\nshape = \"mesh\"\nmesh = \"" + file + "\"\n" + more;
  };
  auto expect = [&](const std::string& text, const std::string& part) {
    const std::string e = error_of(text);
    EXPECT_NE(e.find(part), std::string::npos) << e;
  };
  expect(scene(dir.write("garbage.obj", std::string("\x01\x02not a mesh at all\xff", 20))),
         "scene.toml:3:8: net.mesh: ");
  expect(scene((dir.path / "missing.obj").string()), "no such file");
  expect(scene(dir.path.string()), "a folder");
  expect(scene(dir.write("points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n")), "no faces");
  expect(scene(dir.write("lines.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\nl 2 3\n")), "only points and lines");
  expect(scene(dir.write("pentagon.obj", "v 0 0 0\nv 1 0 0\nv 2 1 0\nv 1 2 0\nv 0 1 0\nf 1 2 3 4 5\n")),
         "has 5 corners");
  expect(scene(dir.write("flat.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n")), "no area");
  expect(scene(dir.write("fan.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nf 1 2 3\nf 2 1 4\nf 1 2 5\n")),
         "non-manifold edge");
  const std::string square = dir.write("square.obj", "v 0 0 0\nv 1 0 0\nv 1 0 1\nv 0 0 1\nf 1 2 3 4\n");
  expect(scene(square, "pins = [\"loop_3\"]\n"),
         "scene.toml:4:8: net.pins: this mesh has no \"loop_3\" (its open edges make 1 loops");
  expect(scene(square, "pin_knots = [7]\n"), "net.pin_knots: knot 7: the net has knots 0 to 3");
  expect(scene(square, "[[net.pin_boxes]]\nmin_m = [5, 5, 5]\nmax_m = [6, 6, 6]\n"),
         "net.pin_boxes[0] selects no knots (the net's knots lie in x 0 to 1");
  expect(scene(square, "[[net.pin_boxes]]\nmin_m = [1, 1, 1]\nmax_m = [0, 0, 0]\n"), "at least its min_m");
  expect(scene(square, "mesh_scale = 0.0\n"), "net.mesh_scale: must be positive");
  EXPECT_EQ(error_of(scene(square)), "(no error)");
  // Another shape's keys on a mesh: a warning each, nothing else.
  const Scene s = load_scene_text(scene(square, "radius_m = 0.5\nfaces = [\"y-\"]\n"), "scene.toml");
  ASSERT_EQ(s.warnings.size(), 2u);
  EXPECT_NE(s.warnings[0].find("net.faces does nothing on a mesh net (box nets only)"), std::string::npos)
      << s.warnings[0];
  EXPECT_NE(s.warnings[1].find("net.radius_m does nothing on a mesh net (cylinder and disc nets only)"),
            std::string::npos)
      << s.warnings[1];
}

}  // namespace
}  // namespace swish
