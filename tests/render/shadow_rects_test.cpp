// The shadowed ground's screen rectangles: they hold where the casters'
// shadows fall (worked out here from the sun's direction), they are the
// whole frame when they cannot be bounded, and each ball gets its own.

#include "render/shadow_rects.hpp"

#include <gtest/gtest.h>

#include "render/camera.hpp"

namespace swish::render {
namespace {

using Vec3 = Eigen::Vector3f;
constexpr int kW = 640, kH = 360;

Eigen::Matrix4f view_proj() {
  Camera c;
  c.eye = {0, 6, 10};
  c.target = {0, 0, 0};
  return camera_view_proj(c, static_cast<float>(kW) / kH);
}

bool inside(const ScreenRect& r, const Vec3& world) {
  const Eigen::Vector4f q = view_proj() * Eigen::Vector4f(world.x(), world.y(), world.z(), 1.0f);
  const float x = (q.x() / q.w() * 0.5f + 0.5f) * kW, y = (q.y() / q.w() * 0.5f + 0.5f) * kH;
  const auto f = [](int v) { return static_cast<float>(v); };
  return x >= f(r.x) && x <= f(r.x + r.width) && y >= f(r.y) && y <= f(r.y + r.height);
}

// A small box at height 1 to 1.2 m above ground at -1 under a sun from the
// side: the shadow of its top lies (1 + 1.2) / l.y along -l's ground part.
TEST(ShadowRect, HoldsTheBoxAndItsShadowOnTheGroundButLittleMore) {
  const Vec3 lo(-0.1f, 0.0f, -0.1f), hi(0.1f, 0.2f, 0.1f), sun = Vec3(0.6f, 1.0f, 0.2f).normalized();
  const ScreenRect r = shadow_rect(-1.0f, lo, hi, sun, view_proj(), kW, kH);
  const float run = 1.2f / sun.y();
  const Vec3 shadow_of_top(-sun.x() * run, -1.0f, -sun.z() * run);
  EXPECT_TRUE(inside(r, shadow_of_top));
  EXPECT_TRUE(inside(r, Vec3(0, -1, 0)));
  EXPECT_FALSE(inside(r, Vec3(2.0f, -1.0f, 0.0f)));  // the other side
  EXPECT_LT(r.width * r.height, kW * kH / 10);
}

TEST(ShadowRect, ALowSunOrAPointBehindTheCameraGivesTheWholeFrame) {
  const ScreenRect full{0, 0, kW, kH};
  const Vec3 lo(-0.1f, 0.0f, -0.1f), hi(0.1f, 0.2f, 0.1f);
  EXPECT_EQ(shadow_rect(-1.0f, lo, hi, Vec3(1.0f, 0.03f, 0.0f).normalized(), view_proj(), kW, kH), full);
  EXPECT_EQ(shadow_rect(-1.0f, Vec3(-0.1f, 0.0f, 20.0f), Vec3(0.1f, 0.2f, 21.0f), Vec3::UnitY(), view_proj(), kW, kH),
            full);
}

TEST(ShadowRect, StaysInsideTheFrame) {
  const ScreenRect r = shadow_rect(-1.0f, Vec3(-50, 0, -50), Vec3(50, 1, 5), Vec3::UnitY(), view_proj(), kW, kH);
  EXPECT_GE(r.x, 0);
  EXPECT_GE(r.y, 0);
  EXPECT_LE(r.x + r.width, kW);
  EXPECT_LE(r.y + r.height, kH);
}

TEST(ShadowRects, EachBallHasItsOwnAndTheNetAndFrameShareOne) {
  DrawList d;
  d.ground_y = -1.0f;
  d.segments.push_back({{-1, 0, 0}, {1, 0, 0}, 0.01f, {1, 1, 1}});
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.block<3, 3>(0, 0) *= 0.1f;
  d.meshes.push_back({MeshKind::kCylinder, m, {}, false});
  for (float x : {-3.0f, 3.0f}) {
    m.block<3, 1>(0, 3) = Vec3(x, 2, 0);
    d.meshes.push_back({MeshKind::kBall, m, {}, true});
  }
  const std::vector<ScreenRect> rects = shadow_rects(d, Vec3::UnitY(), view_proj(), kW, kH);
  ASSERT_EQ(rects.size(), 3u);
  EXPECT_TRUE(inside(rects[0], Vec3(-3, -1, 0)));
  EXPECT_TRUE(inside(rects[1], Vec3(3, -1, 0)));
  EXPECT_TRUE(inside(rects[2], Vec3(0, -1, 0)));
  EXPECT_FALSE(inside(rects[2], Vec3(-3, -1, 0)));
  EXPECT_TRUE(shadow_rects(DrawList{}, Vec3::UnitY(), view_proj(), kW, kH).empty());
}

}  // namespace
}  // namespace swish::render
