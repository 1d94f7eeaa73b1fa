// The frame's transforms against what they are defined to do: the eye at
// the origin looking down -z, the field of view at the frame's edge, the
// near and far planes at depth -1 and 1, the casters inside the sun's cube.

#include "render/camera.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>

namespace swish::render {
namespace {

using Vec3 = Eigen::Vector3f;

Vec3 project(const Eigen::Matrix4f& m, const Vec3& p) {
  const Eigen::Vector4f q = m * Eigen::Vector4f(p.x(), p.y(), p.z(), 1.0f);
  return q.head<3>() / q.w();
}

TEST(LookAt, TakesTheEyeToTheOriginAndTheTargetDownMinusZ) {
  const Vec3 eye(8, 6, 8), target(2, 1, 2), up(0, 1, 0);
  const Eigen::Matrix4f v = look_at(eye, target, up);
  EXPECT_LT(project(v, eye).norm(), 1e-5f);
  const Vec3 t = project(v, target);
  EXPECT_NEAR(t.x(), 0.0f, 1e-5f);
  EXPECT_NEAR(t.y(), 0.0f, 1e-5f);
  EXPECT_NEAR(t.z(), -(target - eye).norm(), 1e-4f);
  // A rotation: lengths are kept, and up stays up.
  EXPECT_NEAR((v.block<3, 3>(0, 0).determinant()), 1.0f, 1e-5f);
  EXPECT_GT(project(v, eye + up).y(), 0.0f);
}

TEST(LookAt, StraightDownStillGivesARotation) {
  const Eigen::Matrix4f v = look_at({0, 10, 0}, {0, 0, 0}, {0, 1, 0});
  EXPECT_NEAR((v.block<3, 3>(0, 0).determinant()), 1.0f, 1e-5f);
  EXPECT_NEAR(project(v, {0, 0, 0}).z(), -10.0f, 1e-4f);
}

TEST(Perspective, TheFieldOfViewMeetsTheFramesEdgeAndTheDepthRangeIsMinusOneToOne) {
  const float fov = 50.0f, aspect = 16.0f / 9.0f, near = 0.1f, far = 100.0f;
  const Eigen::Matrix4f p = perspective(fov, aspect, near, far);
  const float half = std::tan(fov * 3.14159265f / 360.0f);
  const float d = 7.0f;
  EXPECT_NEAR(project(p, {0, d * half, -d}).y(), 1.0f, 1e-5f);
  EXPECT_NEAR(project(p, {d * half * aspect, 0, -d}).x(), 1.0f, 1e-5f);
  EXPECT_NEAR(project(p, {0, 0, -near}).z(), -1.0f, 1e-4f);
  EXPECT_NEAR(project(p, {0, 0, -far}).z(), 1.0f, 1e-4f);
}

TEST(CameraViewProj, TheTargetIsTheFramesCentre) {
  Camera c;
  c.eye = {3, 2, 9};
  c.target = {-1, 0.5f, 0};
  const Vec3 t = project(camera_view_proj(c, 1.5f), c.target);
  EXPECT_NEAR(t.x(), 0.0f, 1e-5f);
  EXPECT_NEAR(t.y(), 0.0f, 1e-5f);
  EXPECT_GT(t.z(), -1.0f);
  EXPECT_LT(t.z(), 1.0f);
}

// Every corner of the casters' box lands inside the clip cube, for suns
// from overhead to low, so the shadow map holds every caster.
TEST(LightViewProj, TheCastersBoxFitsTheClipCube) {
  const Vec3 lo(-1.5f, -0.2f, 0.5f), hi(2.5f, 3.0f, 1.5f);
  for (const Vec3& sun : {Vec3(0, 1, 0), Vec3(-0.4f, 1.0f, -0.3f), Vec3(1, 0.1f, 0.2f)}) {
    const Eigen::Matrix4f m = light_view_proj(lo, hi, sun.normalized());
    for (int k = 0; k < 8; ++k) {
      const Vec3 c((k & 1) ? hi.x() : lo.x(), (k & 2) ? hi.y() : lo.y(), (k & 4) ? hi.z() : lo.z());
      const Vec3 q = project(m, c);
      EXPECT_LE(q.cwiseAbs().maxCoeff(), 1.0f + 1e-5f) << sun.transpose() << " corner " << k;
    }
    // The box's centre lies on the sun's axis.
    const Vec3 centre = project(m, 0.5f * (lo + hi));
    EXPECT_NEAR(centre.x(), 0.0f, 1e-5f);
    EXPECT_NEAR(centre.y(), 0.0f, 1e-5f);
  }
}

}  // namespace
}  // namespace swish::render
