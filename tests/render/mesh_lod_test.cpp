// A mesh's coarser levels: fewer triangles each, an error that grows with
// them and bounds how far a level strays from the surface (the shipped ball
// is a unit sphere, so a triangle's distance from it is a closed form), the
// surface still closed; and the level a draw picks for a pixel's size.

#include "render/mesh_lod.hpp"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include "render/asset_import.hpp"
#include "tests/render/render_test_support.hpp"

namespace swish::render {
namespace {

using testing_support::kAssets;

Eigen::Vector3f vertex(const Mesh& m, std::uint32_t i) {
  return {m.position[3 * i], m.position[3 * i + 1], m.position[3 * i + 2]};
}

// How far the triangles of `index` come inside the unit sphere: the least
// |p| over each triangle's corners, edge midpoints and centre, taken from 1.
float depth_inside_unit_sphere(const Mesh& m, const std::vector<std::uint32_t>& index) {
  float worst = 0.0f;
  for (std::size_t t = 0; t < index.size(); t += 3) {
    const Eigen::Vector3f a = vertex(m, index[t]), b = vertex(m, index[t + 1]), c = vertex(m, index[t + 2]);
    for (const Eigen::Vector3f& p : {a, b, c, Eigen::Vector3f((a + b) / 2), Eigen::Vector3f((b + c) / 2),
                                     Eigen::Vector3f((c + a) / 2), Eigen::Vector3f((a + b + c) / 3)})
      worst = std::max(worst, 1.0f - p.norm());
  }
  return worst;
}

TEST(MeshLod, TheBallsLevelsHaveFewerTrianglesAndBoundTheirDeviation) {
  const Mesh ball = load_mesh(kAssets + "ball.obj");
  const std::vector<MeshLevel> levels = mesh_levels(ball);
  ASSERT_GE(levels.size(), 2u);
  EXPECT_EQ(levels[0].index, ball.index);
  EXPECT_EQ(levels[0].error, Eigen::Vector3f::Zero());
  for (std::size_t l = 1; l < levels.size(); ++l) {
    SCOPED_TRACE(l);
    const MeshLevel& level = levels[l];
    EXPECT_LE(level.index.size(), levels[l - 1].index.size() * 3 / 4);
    EXPECT_GE(level.index.size() / 3, 8u);
    EXPECT_GT(level.error.minCoeff(), levels[l - 1].error.maxCoeff());
    const float inside = depth_inside_unit_sphere(ball, level.index);
    // The error's length (what a uniformly scaled ball is judged by) is at
    // least the level's chord depth (what a silhouette loses), and no axis
    // more than twice it: the estimate against the sphere's closed form.
    EXPECT_GE(level.error.norm(), inside) << "inside " << inside;
    EXPECT_LE(level.error.maxCoeff(), 2.0f * inside) << "inside " << inside;
    EXPECT_GT(level.error.minCoeff(), 0.5f * inside) << "inside " << inside;  // a sphere strays every way
  }
}

// Every edge of a closed surface has two triangles (over welded positions:
// the seam's and the poles' vertices are repeated with other uv).
TEST(MeshLod, EveryLevelOfTheBallIsAClosedSurface) {
  const Mesh ball = load_mesh(kAssets + "ball.obj");
  std::map<std::tuple<float, float, float>, int> weld;
  std::vector<int> id(ball.vertices());
  for (std::size_t i = 0; i < ball.vertices(); ++i) {
    const auto key = std::make_tuple(ball.position[3 * i], ball.position[3 * i + 1], ball.position[3 * i + 2]);
    id[i] = weld.emplace(key, static_cast<int>(weld.size())).first->second;
  }
  for (const MeshLevel& level : mesh_levels(ball)) {
    std::map<std::pair<int, int>, int> edges;
    for (std::size_t t = 0; t < level.index.size(); t += 3)
      for (int e = 0; e < 3; ++e) {
        const int a = id[level.index[t + e]], b = id[level.index[t + (e + 1) % 3]];
        ++edges[std::minmax(a, b)];
      }
    for (const auto& [edge, count] : edges)
      ASSERT_EQ(count, 2) << level.index.size() / 3 << " triangles: " << edge.first << "-" << edge.second;
  }
}

// The shipped bar (a cylinder closed at its ends) loses sides where it is
// drawn thin: its coarser level strays from the round bar by about its
// reported error (the chord of its fewer sides, against the closed form).
TEST(MeshLod, TheBarLosesSidesWithinItsError) {
  const Mesh bar = load_mesh(kAssets + "cylinder.obj");
  const std::vector<MeshLevel> levels = mesh_levels(bar);
  ASSERT_GE(levels.size(), 2u);
  for (std::size_t l = 1; l < levels.size(); ++l) {
    SCOPED_TRACE(l);
    EXPECT_LE(levels[l].index.size(), levels[l - 1].index.size() * 3 / 4);
    float inside = 0.0f;  // how far a side triangle's points come inside radius 1
    const std::vector<std::uint32_t>& index = levels[l].index;
    for (std::size_t t = 0; t < index.size(); t += 3) {
      const Eigen::Vector3f a = vertex(bar, index[t]), b = vertex(bar, index[t + 1]), c = vertex(bar, index[t + 2]);
      for (const Eigen::Vector3f& p : {Eigen::Vector3f((a + b) / 2), Eigen::Vector3f((b + c) / 2),
                                       Eigen::Vector3f((c + a) / 2), Eigen::Vector3f((a + b + c) / 3)}) {
        const bool on_a_cap = std::abs(p.y()) < 1e-6f || std::abs(p.y() - 1.0f) < 1e-6f;
        if (!on_a_cap) inside = std::max(inside, 1.0f - std::hypot(p.x(), p.z()));
      }
    }
    EXPECT_GT(inside, 0.0f);
    // Across the bar (x, z) at least its depth and no axis more than twice
    // it; along it (y) nothing: its rings stay at y = 0 and 1.
    EXPECT_GE(std::hypot(levels[l].error.x(), levels[l].error.z()), inside) << "inside " << inside;
    EXPECT_LE(levels[l].error.maxCoeff(), 2.0f * inside) << "inside " << inside;
    EXPECT_EQ(levels[l].error.y(), 0.0f);
  }
}

// A flat grid of 12 x 12 squares simplifies with no error (it is flat) and
// keeps every vertex of its open edge (where a cylinder meets its joints).
TEST(MeshLod, AFlatGridLosesNothingAndKeepsItsEdge) {
  const int n = 12;
  Mesh grid;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      grid.position.insert(grid.position.end(), {static_cast<float>(i), 0.0f, static_cast<float>(j)});
      grid.normal.insert(grid.normal.end(), {0.0f, 1.0f, 0.0f});
      grid.uv.insert(grid.uv.end(), {static_cast<float>(i) / n, static_cast<float>(j) / n});
    }
  auto at = [&](int i, int j) { return static_cast<std::uint32_t>(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      grid.index.insert(grid.index.end(),
                        {at(i, j), at(i, j + 1), at(i + 1, j + 1), at(i, j), at(i + 1, j + 1), at(i + 1, j)});
  const std::vector<MeshLevel> levels = mesh_levels(grid, 8);
  ASSERT_GE(levels.size(), 2u);
  for (const MeshLevel& level : levels) {
    EXPECT_LT(level.error.maxCoeff(), 1e-5f);
    std::vector<bool> used(grid.vertices(), false);
    for (std::uint32_t v : level.index) used[v] = true;
    for (int k = 0; k <= n; ++k)
      for (std::uint32_t edge : {at(k, 0), at(k, n), at(0, k), at(n, k)}) EXPECT_TRUE(used[edge]) << edge;
  }
  EXPECT_LE(levels.back().index.size() / 3, static_cast<std::size_t>(n * n * 2 / 4));
}

TEST(MeshLod, APixelsSizePicksTheCoarsestLevelWithinAQuarterOfIt) {
  using V = Eigen::Vector3f;
  const std::vector<V> errors{V::Zero(), V(0.03f, 0.0f, 0.04f), V(0.3f, 0.0f, 0.4f)};  // 0.05 and 0.5 long
  const V one = V::Ones();
  EXPECT_EQ(pick_level(errors, one, 0.19f), 0u);
  EXPECT_EQ(pick_level(errors, one, 0.2f), 1u);
  EXPECT_EQ(pick_level(errors, one, 2.0f), 2u);
  EXPECT_EQ(pick_level(errors, 10.0f * one, 2.0f), 1u);  // drawn ten times the mesh's size
  // A bar drawn 100 times as long as it is wide: its length does not count.
  EXPECT_EQ(pick_level(errors, V(0.01f, 1.0f, 0.01f), 0.02f), 2u);
  EXPECT_EQ(pick_level(errors, V(1.0f, 0.01f, 1.0f), 0.5f), 1u);
  EXPECT_EQ(pick_level({V::Zero()}, one, 100.0f), 0u);
}

}  // namespace
}  // namespace swish::render
