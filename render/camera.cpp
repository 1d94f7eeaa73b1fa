#include "render/camera.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace swish::render {

using Mat4 = Eigen::Matrix4f;
using Vec3 = Eigen::Vector3f;

Mat4 look_at(const Vec3& eye, const Vec3& target, const Vec3& up) {
  const Vec3 f = (target - eye).normalized();
  Vec3 s = f.cross(up);
  if (s.squaredNorm() < 1e-12f) s = f.cross(Vec3(0, 0, 1));
  s.normalize();
  const Vec3 u = s.cross(f);
  Mat4 m = Mat4::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(eye);
  m(1, 3) = -u.dot(eye);
  m(2, 3) = f.dot(eye);
  return m;
}

Mat4 perspective(float fov_deg, float aspect, float near, float far) {
  const float t = 1.0f / std::tan(fov_deg * 3.14159265f / 360.0f);
  Mat4 m = Mat4::Zero();
  m(0, 0) = t / aspect;
  m(1, 1) = t;
  m(2, 2) = (far + near) / (near - far);
  m(2, 3) = 2.0f * far * near / (near - far);
  m(3, 2) = -1.0f;
  return m;
}

Mat4 ortho(float half, float near, float far) {
  Mat4 m = Mat4::Identity();
  m(0, 0) = m(1, 1) = 1.0f / half;
  m(2, 2) = -2.0f / (far - near);
  m(2, 3) = -(far + near) / (far - near);
  return m;
}

Mat4 camera_view_proj(const Camera& camera, float aspect) {
  return perspective(camera.fov_deg, aspect, 0.05f, 400.0f) * look_at(camera.eye, camera.target, camera.up);
}

Mat4 light_view_proj(const Vec3& bounds_min, const Vec3& bounds_max, const Vec3& light) {
  const Vec3 center = 0.5f * (bounds_min + bounds_max);
  const float radius = std::max(0.5f * (bounds_max - bounds_min).norm(), 0.5f);
  return ortho(radius, 0.0f, 4.0f * radius) * look_at(center + 2.0f * radius * light, center, Vec3::UnitY());
}

}  // namespace swish::render
