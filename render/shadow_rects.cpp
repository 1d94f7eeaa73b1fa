#include "render/shadow_rects.hpp"

#include <algorithm>
#include <cmath>

namespace swish::render {

using Vec3 = Eigen::Vector3f;

ScreenRect shadow_rect(float ground_y, const Vec3& box_min, const Vec3& box_max, const Vec3& light,
                       const Eigen::Matrix4f& view_proj, int width, int height) {
  const ScreenRect full{0, 0, width, height};
  if (light.y() < 0.05f) return full;
  float x0 = 1e30f, y0 = 1e30f, x1 = -1e30f, y1 = -1e30f;
  for (int k = 0; k < 8; ++k) {
    const Vec3 corner((k & 1) ? box_max.x() : box_min.x(), (k & 2) ? box_max.y() : box_min.y(),
                      (k & 4) ? box_max.z() : box_min.z());
    const float above = std::max(corner.y() - ground_y, 0.0f);
    const Vec3 on_ground(corner.x(), ground_y, corner.z());
    for (const Vec3& p : {on_ground, Vec3(on_ground - (above / light.y()) * Vec3(light.x(), 0.0f, light.z()))}) {
      const Eigen::Vector4f q = view_proj * Eigen::Vector4f(p.x(), p.y(), p.z(), 1.0f);
      if (q.w() <= 1e-4f) return full;
      const float sx = (q.x() / q.w() * 0.5f + 0.5f) * static_cast<float>(width);
      const float sy = (q.y() / q.w() * 0.5f + 0.5f) * static_cast<float>(height);
      x0 = std::min(x0, sx);
      x1 = std::max(x1, sx);
      y0 = std::min(y0, sy);
      y1 = std::max(y1, sy);
    }
  }
  const int ix0 = std::clamp(static_cast<int>(std::floor(x0)) - 2, 0, width);
  const int iy0 = std::clamp(static_cast<int>(std::floor(y0)) - 2, 0, height);
  const int ix1 = std::clamp(static_cast<int>(std::ceil(x1)) + 2, 0, width);
  const int iy1 = std::clamp(static_cast<int>(std::ceil(y1)) + 2, 0, height);
  return {ix0, iy0, ix1 - ix0, iy1 - iy0};
}

std::vector<ScreenRect> shadow_rects(const DrawList& list, const Vec3& light, const Eigen::Matrix4f& view_proj,
                                     int width, int height) {
  std::vector<ScreenRect> out;
  Vec3 lo = Vec3::Constant(1e30f), hi = Vec3::Constant(-1e30f);
  auto grow = [&](const Vec3& p, float r) {
    lo = lo.cwiseMin(p - Vec3::Constant(r));
    hi = hi.cwiseMax(p + Vec3::Constant(r));
  };
  for (const Segment& seg : list.segments) {
    grow(seg.a, seg.radius);
    grow(seg.b, seg.radius);
  }
  for (const Knot& k : list.knots) grow(k.center, k.radius);
  for (const MeshInstance& mi : list.meshes) {
    // A mesh's box: its unit mesh (within [-1, 1]^3) through its transform.
    Vec3 mlo = Vec3::Constant(1e30f), mhi = Vec3::Constant(-1e30f);
    for (int k = 0; k < 8; ++k) {
      const Eigen::Vector4f c =
          mi.model * Eigen::Vector4f((k & 1) ? 1.0f : -1.0f, (k & 2) ? 1.0f : -1.0f, (k & 4) ? 1.0f : -1.0f, 1.0f);
      mlo = mlo.cwiseMin(c.head<3>());
      mhi = mhi.cwiseMax(c.head<3>());
    }
    if (mi.own_shadow_rect) {
      out.push_back(shadow_rect(list.ground_y, mlo, mhi, light, view_proj, width, height));
    } else {
      grow(mlo, 0.0f);
      grow(mhi, 0.0f);
    }
  }
  if (lo.x() <= hi.x()) out.push_back(shadow_rect(list.ground_y, lo, hi, light, view_proj, width, height));
  return out;
}

}  // namespace swish::render
