// Nets woven from faces: the mesh rule against the flat net's grid, welding,
// the triangle rule, the mesh's faults.

#include "engine/net_mesh.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "engine/net_builder.hpp"

namespace swish {
namespace {

constexpr std::array<bool, kSpringKinds> kAll{true, true, true};

NetSpec flat_spec(int nx, int nz) {
  NetSpec s;
  s.shape = NetShape::kFlat;
  s.origin_m = {0.3, 1.2, -0.7};
  s.size_m = {1.7, 0.0, 1.1};
  s.points = {nx, 1, nz};
  s.pins = {"corners"};
  s.faces.clear();
  s.frame_radius_m = 0.0;
  return s;
}

// The flat net's grid as a quad mesh: its knots, and a quad per cell written
// as the flat net turns its cells (u, v), (u+1, v), (u+1, v+1), (u, v+1).
NetMesh grid_mesh(const NetGeometry& flat, int nx, int nz) {
  NetMesh m;
  m.x = flat.x;
  for (int u = 0; u + 1 < nx; ++u)
    for (int v = 0; v + 1 < nz; ++v)
      m.faces.push_back({u * nz + v, (u + 1) * nz + v, (u + 1) * nz + v + 1, u * nz + v + 1});
  return m;
}

void expect_same_springs(const NetGeometry& flat, const WovenMesh& w) {
  for (int k = 0; k < kSpringKinds; ++k) {
    SCOPED_TRACE(spring_kind_name(static_cast<SpringKind>(k)));
    EXPECT_EQ(w.springs[k].i, flat.springs[k].i);
    EXPECT_EQ(w.springs[k].j, flat.springs[k].j);
    EXPECT_EQ(w.springs[k].rest_m, flat.springs[k].rest_m);  // bit for bit
  }
  EXPECT_EQ(w.cells, flat.cells);
}

// A quad grid in the flat net's knot order weaves the flat net: the same
// springs in the same order, the same rest lengths and cells, on grids of
// odd and even counts, long and short.
TEST(NetMesh, AQuadGridWeavesTheFlatNetsSprings) {
  for (const auto& [nx, nz] : {std::pair{2, 2}, {3, 2}, {8, 5}, {9, 9}, {16, 3}}) {
    SCOPED_TRACE(std::to_string(nx) + " x " + std::to_string(nz));
    const NetGeometry flat = build_net(flat_spec(nx, nz));
    expect_same_springs(flat, weave_mesh(grid_mesh(flat, nx, nz), FlapKind::kShear, kAll));
  }
}

// Welding numbers knots by position: the grid's vertices shuffled, each
// face split into its own copies of its corners (as an OBJ with split
// normals is read), faces shuffled and turned to start at another corner:
// the welded mesh weaves the flat net all the same.
TEST(NetMesh, AShuffledSplitGridWeldsBackToTheFlatNet) {
  const int nx = 7, nz = 6;
  const NetGeometry flat = build_net(flat_spec(nx, nz));
  const NetMesh grid = grid_mesh(flat, nx, nz);
  std::mt19937 rng(7);
  NetMesh raw;
  std::vector<Eigen::Vector3d> pts;
  std::vector<std::array<std::int32_t, 4>> faces = grid.faces;
  std::shuffle(faces.begin(), faces.end(), rng);
  for (auto& f : faces) {
    std::rotate(f.begin(), f.begin() + static_cast<int>(rng() % 4), f.end());
    for (auto& c : f) {
      // A copy within a micrometre of the corner, or the corner itself.
      Eigen::Vector3d p = grid.x.col(c);
      if (rng() % 2 && !pts.empty()) p += Eigen::Vector3d(3e-7, -2e-7, 1e-7);
      pts.push_back(p);
      c = static_cast<std::int32_t>(pts.size() - 1);
    }
  }
  // Corner copies first in the file: the grid's own positions must win the
  // weld, so put one exact copy of each knot before all the others.
  NetMesh exact;
  exact.x.resize(3, grid.x.cols() + static_cast<Eigen::Index>(pts.size()));
  exact.x.leftCols(grid.x.cols()) = grid.x;
  for (std::size_t k = 0; k < pts.size(); ++k) exact.x.col(grid.x.cols() + static_cast<Eigen::Index>(k)) = pts[k];
  for (auto f : faces) {
    for (auto& c : f) c += static_cast<std::int32_t>(grid.x.cols());
    exact.faces.push_back(f);
  }
  std::size_t dropped = 0;
  const NetMesh welded = weld_mesh(exact, 1e-6, &dropped);
  EXPECT_EQ(welded.x.cols(), nx * nz);
  EXPECT_EQ(dropped, pts.size());
  EXPECT_EQ(welded.x, flat.x);
  // The faces' turn was kept but their first corner moved: the cells split
  // along the same diagonals once each quad starts at its lowest knot.
  const WovenMesh w = weave_mesh(welded, FlapKind::kShear, kAll);
  for (int k = 0; k < kSpringKinds; ++k) {
    EXPECT_EQ(w.springs[k].i, flat.springs[k].i);
    EXPECT_EQ(w.springs[k].j, flat.springs[k].j);
    EXPECT_EQ(w.springs[k].rest_m, flat.springs[k].rest_m);
  }
  EXPECT_EQ(w.cells, flat.cells);
}

// Vertices join within the tolerance and not beyond it; vertices in no face
// are left out and counted.
TEST(NetMesh, WeldingJoinsWithinTheToleranceOnly) {
  NetMesh raw;
  raw.x.resize(3, 7);
  raw.x << 0, 1, 0, 1.0005, 0, 1, 5,  //
      0, 0, 1, 0, 1, 1, 5,            //
      0, 0, 0, 0, 0, 0, 5;
  raw.faces = {{0, 1, 2, -1}, {3, 5, 4, -1}};  // 3 is 1 moved 0.5 mm, 4 is 2
  std::size_t dropped = 0;
  EXPECT_EQ(weld_mesh(raw, 1e-3, &dropped).x.cols(), 4);
  EXPECT_EQ(dropped, 3u);  // 3 and 4 joined, 6 in no face
  EXPECT_EQ(weld_mesh(raw, 1e-4, &dropped).x.cols(), 5);
  EXPECT_EQ(weld_mesh(raw, 0.0, &dropped).x.cols(), 5);  // 2 and 4 are the same point
}

// Two triangles sharing an edge: five structural springs, one flap between
// the far corners taking the kind the scene says, no grid bends.
TEST(NetMesh, ATrianglePairGetsOneFlapSpring) {
  NetMesh m;
  m.x.resize(3, 4);
  m.x << 0, 1, 1, 0,  //
      0, 0, 0, 0,     //
      0, 0, 1, 1;
  m.faces = {{0, 1, 2, -1}, {0, 2, 3, -1}};
  for (FlapKind kind : {FlapKind::kShear, FlapKind::kBending}) {
    const WovenMesh w = weave_mesh(m, kind, kAll);
    EXPECT_EQ(w.springs[0].size(), 5u);
    const SpringSet& flap = w.springs[kind == FlapKind::kShear ? 1 : 2];
    const SpringSet& none = w.springs[kind == FlapKind::kShear ? 2 : 1];
    ASSERT_EQ(flap.size(), 1u);
    EXPECT_EQ(std::minmax(flap.i[0], flap.j[0]), std::minmax(1, 3));
    EXPECT_DOUBLE_EQ(flap.rest_m[0], std::sqrt(2.0));
    EXPECT_EQ(none.size(), 0u);
    EXPECT_EQ(w.flaps, 1u);
    ASSERT_EQ(w.loops.size(), 1u);
    EXPECT_EQ(w.loops[0], (std::vector<std::int32_t>{0, 1, 2, 3}));
  }
}

// A triangulated grid (each quad split along one diagonal): structural on
// every edge (the diagonals too), a flap across each interior edge.
TEST(NetMesh, ATriangulatedGridHasAFlapPerInteriorEdge) {
  const int nx = 5, nz = 4;
  const NetGeometry flat = build_net(flat_spec(nx, nz));
  NetMesh m;
  m.x = flat.x;
  for (const auto& q : grid_mesh(flat, nx, nz).faces) {
    m.faces.push_back({q[0], q[1], q[2], -1});
    m.faces.push_back({q[0], q[2], q[3], -1});
  }
  const WovenMesh w = weave_mesh(m, FlapKind::kBending, kAll);
  const std::size_t cells = (nx - 1) * (nz - 1);
  const std::size_t edges = (nx - 1) * nz + nx * (nz - 1) + cells;
  EXPECT_EQ(w.springs[0].size(), edges);
  const std::size_t boundary = 2 * (nx - 1) + 2 * (nz - 1);
  EXPECT_EQ(w.flaps, edges - boundary);
  EXPECT_EQ(w.grid_bends, 0u);
  EXPECT_EQ(w.cells.size(), 2 * cells);
}

// A mesh's faults are errors that say what and where.
TEST(NetMesh, FaultsAreNamed) {
  NetMesh m;
  m.x.resize(3, 5);
  m.x << 0, 1, 0, 2, 1,  //
      0, 0, 1, 0, 0,     //
      0, 0, 0, 0, 1;
  auto message = [&](std::vector<std::array<std::int32_t, 4>> faces) {
    m.faces = std::move(faces);
    try {
      weave_mesh(m, FlapKind::kShear, kAll);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message({}).find("no faces"), std::string::npos);
  EXPECT_NE(message({{0, 1, 9, -1}}).find("names knot 9"), std::string::npos);
  EXPECT_NE(message({{0, 1, 1, -1}}).find("knot 1 at (1, 0, 0) twice"), std::string::npos);
  EXPECT_NE(message({{0, 1, 3, -1}}).find("no area"), std::string::npos);  // 0, 1, 3 on the x axis
  const std::string fan = message({{0, 1, 2, -1}, {1, 0, 4, -1}, {0, 1, 4, 2}});
  EXPECT_NE(fan.find("non-manifold"), std::string::npos) << fan;
  EXPECT_NE(fan.find("knot 0 at (0, 0, 0) to knot 1 at (1, 0, 0)"), std::string::npos) << fan;
  EXPECT_EQ(message({{0, 1, 2, -1}, {1, 0, 4, -1}}), "no error");
}

}  // namespace
}  // namespace swish
