#include "render/view.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <functional>
#include <utility>
#include <vector>

namespace swish::render {

namespace {

Eigen::Vector3f f(const Eigen::Vector3d& v) { return v.cast<float>(); }

// Cylinder of radius r from a to b: the unit cylinder (y from 0 to 1) scaled,
// turned from +y onto b - a, and moved to a.
Eigen::Matrix4f cylinder(const Eigen::Vector3f& a, const Eigen::Vector3f& b, float r) {
  const Eigen::Vector3f axis = b - a;
  const float len = axis.norm();
  const Eigen::Quaternionf q = Eigen::Quaternionf::FromTwoVectors(Eigen::Vector3f::UnitY(), axis / len);
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.block<3, 3>(0, 0) = q.toRotationMatrix() * Eigen::Vector3f(r, len, r).asDiagonal();
  m.block<3, 1>(0, 3) = a;
  return m;
}

Eigen::Matrix4f sphere(const Eigen::Vector3f& c, float r, const Eigen::Matrix3f& rotation) {
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.block<3, 3>(0, 0) = rotation * r;
  m.block<3, 1>(0, 3) = c;
  return m;
}

// Flat-shaded triangles into a mesh (their own corners each).
void add_triangle(Mesh& m, const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& c) {
  const Eigen::Vector3f n = (b - a).cross(c - a).normalized();
  for (const Eigen::Vector3f* p : {&a, &b, &c}) {
    const auto base = static_cast<std::uint32_t>(m.vertices());
    m.position.insert(m.position.end(), {p->x(), p->y(), p->z()});
    m.normal.insert(m.normal.end(), {n.x(), n.y(), n.z()});
    m.uv.insert(m.uv.end(), {0.0f, 0.0f});
    m.index.push_back(base);
  }
}

Mesh unit_cube() {
  Mesh m;
  for (int axis = 0; axis < 3; ++axis)
    for (float side : {-0.5f, 0.5f}) {
      const int u = (axis + 1) % 3, w = (axis + 2) % 3;
      Eigen::Vector3f c[4];
      for (int k = 0; k < 4; ++k) {
        c[k][axis] = side;
        c[k][u] = (k == 1 || k == 2) ? 0.5f : -0.5f;
        c[k][w] = (k >= 2) ? 0.5f : -0.5f;
      }
      // Turned so that the face looks out of the cube.
      if (side > 0) {
        add_triangle(m, c[0], c[1], c[2]);
        add_triangle(m, c[0], c[2], c[3]);
      } else {
        add_triangle(m, c[0], c[2], c[1]);
        add_triangle(m, c[0], c[3], c[2]);
      }
    }
  return m;
}

Mesh unit_square() {
  Mesh m;
  const Eigen::Vector3f a(-0.5f, 0, -0.5f), b(0.5f, 0, -0.5f), c(0.5f, 0, 0.5f), d(-0.5f, 0, 0.5f);
  add_triangle(m, a, c, b);
  add_triangle(m, a, d, c);
  return m;
}

Eigen::Matrix4f placed(const Eigen::Vector3f& at, const Eigen::Matrix3f& linear) {
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.block<3, 3>(0, 0) = linear;
  m.block<3, 1>(0, 3) = at;
  return m;
}

// Each obstacle as meshes: a box the cube, a plane the square, a sphere and
// a capsule's ends the ball's mesh untextured, a capsule's side the frame's
// cylinder, a mesh its own shape.
void add_obstacles(const Model& model, const ViewSpec& v, DrawList& d,
                   const std::function<void(Eigen::Vector3f, float)>& grow) {
  int mesh_shape = 2;
  for (std::size_t k = 0; k < model.obstacles.size(); ++k) {
    const Obstacle& o = model.obstacles[k];
    const Eigen::Vector3f colour =
        k < v.obstacle_colors.size() ? f(v.obstacle_colors[k]) : Eigen::Vector3f(0.55f, 0.56f, 0.6f);
    const Material mat{colour, Texture::kNone, 24.0f};
    const float r = static_cast<float>(o.radius_m);
    switch (o.shape) {
      case Obstacle::Shape::kBox:
        d.meshes.push_back({MeshKind::kShape,
                            placed(f(o.a), o.rotation.cast<float>() * (2.0f * f(o.half)).asDiagonal()), mat, false, 0});
        grow(f(o.a), static_cast<float>(o.half.norm()));
        break;
      case Obstacle::Shape::kPlane: {
        const Eigen::Matrix3f turn =
            Eigen::Quaternionf::FromTwoVectors(Eigen::Vector3f::UnitY(), f(o.b)).toRotationMatrix();
        d.meshes.push_back({MeshKind::kShape, placed(f(o.a), turn * kPlaneDrawnM), mat, false, 1});
        break;
      }
      case Obstacle::Shape::kSphere:
        d.meshes.push_back({MeshKind::kBall, sphere(f(o.a), r, Eigen::Matrix3f::Identity()), mat, false});
        grow(f(o.a), r);
        break;
      case Obstacle::Shape::kCapsule:
        if ((o.b - o.a).norm() > 0.0)
          d.meshes.push_back({MeshKind::kCylinder, cylinder(f(o.a), f(o.b), r), mat, false});
        for (const Eigen::Vector3d& end : {o.a, o.b}) {
          d.meshes.push_back({MeshKind::kBall, sphere(f(end), r, Eigen::Matrix3f::Identity()), mat, false});
          grow(f(end), r);
        }
        break;
      case Obstacle::Shape::kMesh:
        d.meshes.push_back({MeshKind::kShape, Eigen::Matrix4f::Identity(), mat, false, mesh_shape++});
        if (o.mesh) {
          grow(o.mesh->lo().cast<float>(), 0.0f);
          grow(o.mesh->hi().cast<float>(), 0.0f);
        }
        break;
    }
  }
}

}  // namespace

std::vector<Mesh> obstacle_meshes(const Model& model) {
  std::vector<Mesh> out{unit_cube(), unit_square()};
  for (const Obstacle& o : model.obstacles) {
    if (o.shape != Obstacle::Shape::kMesh || !o.mesh) continue;
    Mesh m;
    const auto& v = o.mesh->vertices();
    for (const auto& t : o.mesh->triangles()) {
      const Eigen::Vector3f a = f(v[t[0]]), b = f(v[t[1]]), c = f(v[t[2]]);
      if ((b - a).cross(c - a).squaredNorm() <= 0.0f) continue;
      add_triangle(m, a, b, c);
      if (!o.mesh->closed()) add_triangle(m, a, c, b);
    }
    out.push_back(std::move(m));
  }
  return out;
}

DrawList make_draw_list(const Model& model, const State& s, const ViewSpec& v) {
  DrawList d;
  d.camera.eye = f(v.eye_m);
  d.camera.target = f(v.target_m);
  d.camera.fov_deg = static_cast<float>(v.fov_deg);
  d.ground_y = static_cast<float>(model.ground_y_m);
  d.ground_tile_m = static_cast<float>(v.ground_tile_m);
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(1e30f), hi = Eigen::Vector3f::Constant(-1e30f);
  auto grow = [&](const Eigen::Vector3f& p, float r) {
    lo = lo.cwiseMin(p - Eigen::Vector3f::Constant(r));
    hi = hi.cwiseMax(p + Eigen::Vector3f::Constant(r));
  };

  for (int k = 0; k < kSpringKinds; ++k) {
    if (!v.draw_springs[k]) continue;
    const SpringSet& set = model.springs[k];
    for (std::size_t n = 0; n < set.size(); ++n)
      d.segments.push_back(
          {f(s.x.col(set.i[n])), f(s.x.col(set.j[n])), static_cast<float>(v.string_radius_m), f(v.string_color)});
  }
  const bool strings = std::find(v.draw_springs.begin(), v.draw_springs.end(), true) != v.draw_springs.end();
  const float string_radius = strings ? static_cast<float>(v.string_radius_m) : 0.0f;
  for (Eigen::Index p = 0; p < s.x.cols(); ++p) {
    grow(f(s.x.col(p)), 0.0f);
    if (v.draw_knots)
      d.knots.push_back({f(s.x.col(p)), static_cast<float>(v.knot_radius_m), f(v.knot_color), string_radius});
  }
  // The frame: a cylinder mesh per capsule, and a sphere impostor (like the
  // knots) at each distinct end, where capsules meet. Spheres as meshes cost
  // 2,200 triangles each, most of them hidden inside the joints.
  std::vector<std::pair<Eigen::Vector3f, float>> joints;
  for (const Capsule& c : model.capsules) {
    const float r = static_cast<float>(c.radius_m);
    d.meshes.push_back(
        {MeshKind::kCylinder, cylinder(f(c.a), f(c.b), r), {f(v.frame_color), Texture::kNone, 64.0f}, false});
    for (const Eigen::Vector3d& end : {c.a, c.b}) {
      const Eigen::Vector3f e = f(end);
      const bool seen =
          std::any_of(joints.begin(), joints.end(), [&](const auto& j) { return j.first == e && j.second == r; });
      if (!seen) joints.emplace_back(e, r);
    }
    grow(f(c.a), r);
    grow(f(c.b), r);
  }
  // Joints first: a knot pinned at a corner lies at the joint's centre, and
  // the first drawn of two impostors at one depth is the one seen.
  std::vector<Knot> joint_knots;
  for (const auto& [at, r] : joints) joint_knots.push_back({at, r, f(v.frame_color)});
  d.knots.insert(d.knots.begin(), joint_knots.begin(), joint_knots.end());
  for (Eigen::Index b = 0; b < s.bx.cols(); ++b) {
    const float r = static_cast<float>(model.throws[static_cast<std::size_t>(b)].radius_m);
    const Eigen::Vector4d q = s.bq.col(b);
    const Eigen::Matrix3f rot =
        Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix().cast<float>();
    d.meshes.push_back(
        {MeshKind::kBall, sphere(f(s.bx.col(b)), r, rot), {Eigen::Vector3f(1, 1, 1), Texture::kBall, 40.0f}, true});
    grow(f(s.bx.col(b)), r);
  }
  add_obstacles(model, v, d, grow);
  if (lo.x() > hi.x()) lo = hi = Eigen::Vector3f::Zero();
  d.bounds_min = lo;
  d.bounds_max = hi;
  return d;
}

}  // namespace swish::render
