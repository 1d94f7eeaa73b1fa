#include "render/impostors.hpp"

#include <Eigen/Geometry>

namespace swish::render {

using Vec3 = Eigen::Vector3f;

std::size_t build_impostors(const DrawList& list, const Facing& facing, std::vector<float>& out, ImpostorSet which) {
  out.clear();
  const bool net = which != ImpostorSet::kJoints, joints = which != ImpostorSet::kNet;
  float shrink_to = 0.0f;
  auto vertex = [&](const Vec3& p, const Vec3& e1, const Vec3& e2, const Vec3& e3, float x, float y, const Vec3& c) {
    out.insert(out.end(), {p.x(), p.y(), p.z(), e1.x(), e1.y(), e1.z(), e2.x(), e2.y(), e2.z(), e3.x(), e3.y(), e3.z(),
                           x, y, c.x(), c.y(), c.z(), shrink_to});
  };
  auto view_dir = [&](const Vec3& p) {
    return facing.directional ? facing.toward : Vec3((facing.toward - p).normalized());
  };
  auto strings = [&] {
    if (!net) return;
    shrink_to = 0.0f;
    for (const Segment& s : list.segments) {
      const Vec3 axis = s.b - s.a;
      if (axis.squaredNorm() == 0.0f) continue;
      const Vec3 mid = 0.5f * (s.a + s.b);
      Vec3 side = axis.cross(view_dir(mid));
      if (side.squaredNorm() < 1e-12f) continue;
      side.normalize();
      const Vec3 toward = side.cross(axis.normalized());
      const Vec3 w = s.radius * side, zero = Vec3::Zero(), t = s.radius * toward;
      vertex(s.a - w, w, zero, t, -1, 0, s.color);
      vertex(s.a + w, w, zero, t, 1, 0, s.color);
      vertex(s.b + w, w, zero, t, 1, 0, s.color);
      vertex(s.b - w, w, zero, t, -1, 0, s.color);
    }
  };
  std::size_t knot_quads = 0;
  auto knots = [&] {
    for (const Knot& k : list.knots) {
      if (!(k.shrink_to > 0.0f ? net : joints)) continue;
      ++knot_quads;
      shrink_to = k.shrink_to;
      const Vec3 to = view_dir(k.center);
      Vec3 right = Vec3::UnitY().cross(to);
      if (right.squaredNorm() < 1e-12f) right = Vec3::UnitX();
      right.normalize();
      const Vec3 up = to.cross(right);
      const Vec3 r = k.radius * right, u = k.radius * up, t = k.radius * to;
      vertex(k.center - r - u, r, u, t, -1, -1, k.color);
      vertex(k.center + r - u, r, u, t, 1, -1, k.color);
      vertex(k.center + r + u, r, u, t, 1, 1, k.color);
      vertex(k.center - r + u, r, u, t, -1, 1, k.color);
    }
  };
  // The net's knots before its strings, so that the renderer can draw the
  // knots no wider than the strings under them and the wider ones over
  // them (the net is blended in the order drawn, no depth among its own).
  if (which == ImpostorSet::kNet) {
    knots();
    strings();
  } else {
    strings();
    knots();
  }
  return knot_quads;
}

std::vector<std::uint32_t> quad_triangles(std::size_t quads) {
  std::vector<std::uint32_t> index;
  index.reserve(6 * quads);
  for (std::uint32_t q = 0; q < quads; ++q)
    index.insert(index.end(), {4 * q, 4 * q + 1, 4 * q + 2, 4 * q, 4 * q + 2, 4 * q + 3});
  return index;
}

}  // namespace swish::render
