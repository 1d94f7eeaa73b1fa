// The obstacles' one query against closed forms, and the mesh hierarchy
// against brute force (the same answers, at a cost that grows with the log
// of the triangles).

#include "engine/contacts/obstacle.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "engine/geometry.hpp"

namespace swish {
namespace {

TEST(Obstacle, PlaneBoxSphereCapsuleAgainstClosedForms) {
  SurfacePoint sp;
  Obstacle plane;
  plane.a = {0, 1, 0};
  plane.b = Eigen::Vector3d(1, 1, 0).normalized();
  ASSERT_TRUE(nearest_surface(plane, {1, 2, 5}, 10.0, &sp));
  EXPECT_NEAR(sp.distance, std::sqrt(2.0), 1e-12);
  EXPECT_TRUE(sp.normal.isApprox(plane.b));
  EXPECT_FALSE(nearest_surface(plane, {1, 2, 5}, 1.0, &sp));
  ASSERT_TRUE(nearest_surface(plane, {-1, 0, 0}, 0.0, &sp));  // behind it: inside
  EXPECT_NEAR(sp.distance, -std::sqrt(2.0), 1e-12);

  Obstacle box;
  box.shape = Obstacle::Shape::kBox;
  box.a = {1, 2, 3};
  box.half = {0.5, 1.0, 2.0};
  box.rotation = Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  // Turned a quarter about y: its local z (2 m half) lies along world x.
  ASSERT_TRUE(nearest_surface(box, {1 + 2.5, 2, 3}, 1.0, &sp));
  EXPECT_NEAR(sp.distance, 0.5, 1e-12);
  EXPECT_TRUE(sp.normal.isApprox(Eigen::Vector3d::UnitX(), 1e-12));
  ASSERT_TRUE(nearest_surface(box, {1, 2.9, 3}, 1.0, &sp));  // inside, 0.1 below the top
  EXPECT_NEAR(sp.distance, -0.1, 1e-12);
  EXPECT_TRUE(sp.normal.isApprox(Eigen::Vector3d::UnitY(), 1e-12));
  ASSERT_TRUE(nearest_surface(box, {1 + 2 + 0.3, 3 + 0.4, 3}, 1.0, &sp));  // past an edge
  EXPECT_NEAR(sp.distance, 0.5, 1e-12);

  Obstacle ball;
  ball.shape = Obstacle::Shape::kSphere;
  ball.a = {0, 0, 0};
  ball.radius_m = 2.0;
  ASSERT_TRUE(nearest_surface(ball, {0, 0, 2.5}, 1.0, &sp));
  EXPECT_NEAR(sp.distance, 0.5, 1e-12);
  EXPECT_TRUE(sp.point.isApprox(Eigen::Vector3d(0, 0, 2)));

  Obstacle pole;
  pole.shape = Obstacle::Shape::kCapsule;
  pole.a = {0, 0, 0};
  pole.b = {0, 3, 0};
  pole.radius_m = 0.1;
  ASSERT_TRUE(nearest_surface(pole, {0.4, 1.5, 0}, 1.0, &sp));
  EXPECT_NEAR(sp.distance, 0.3, 1e-12);
  ASSERT_TRUE(nearest_surface(pole, {0, 3.5, 0}, 1.0, &sp));  // past its end: round
  EXPECT_NEAR(sp.distance, 0.4, 1e-12);
}

// A wavy sheet of 20,000 triangles: the hierarchy finds what testing every
// triangle finds, opening few of its nodes.
TEST(Obstacle, TheMeshHierarchyAgreesWithBruteForce) {
  const int n = 101;
  std::vector<Eigen::Vector3d> v;
  std::vector<std::array<std::int32_t, 3>> t;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) v.emplace_back(0.05 * i, 0.1 * std::sin(0.3 * i) * std::cos(0.2 * j), 0.05 * j);
  for (int i = 0; i + 1 < n; ++i)
    for (int j = 0; j + 1 < n; ++j) {
      const int a = i * n + j;
      t.push_back({a, a + n, a + n + 1});
      t.push_back({a, a + n + 1, a + 1});
    }
  const MeshCollider mesh(v, t);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-0.5, 5.5);
  std::int64_t visited = 0;
  int hits = 0;
  for (int q = 0; q < 300; ++q) {
    const Eigen::Vector3d p(u(rng), 0.6 * (u(rng) - 2.5) / 3.0, u(rng));
    double best = 0.4;
    for (const auto& tri : t) {
      const Eigen::Vector3d w = closest_on_triangle(v[tri[0]], v[tri[1]], v[tri[2]], p);
      best = std::min(best, (p - (w[0] * v[tri[0]] + w[1] * v[tri[1]] + w[2] * v[tri[2]])).norm());
    }
    SurfacePoint sp;
    const bool hit = mesh.nearest(p, 0.4, &sp, &visited);
    EXPECT_EQ(hit, best < 0.4);
    if (hit) {
      EXPECT_NEAR(sp.distance, best, 1e-12);
      ++hits;
    }
  }
  EXPECT_GT(hits, 50);
  // Each query opens a small part of the ~10,000 nodes.
  EXPECT_LT(visited / 300, 400);
}

}  // namespace
}  // namespace swish
