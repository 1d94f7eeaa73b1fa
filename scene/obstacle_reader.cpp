#include "scene/obstacle_reader.hpp"

#include <Eigen/Geometry>
#include <numbers>
#include <sstream>

#include "engine/limits.hpp"
#include "scene/net_mesh_file.hpp"

namespace swish {

namespace {

struct ShapeKeys {
  const char* name;
  Obstacle::Shape shape;
  std::vector<std::string> keys;  // the placing keys it takes
};

const std::vector<ShapeKeys>& shapes() {
  static const std::vector<ShapeKeys> s = {
      {"plane", Obstacle::Shape::kPlane, {"point_m", "normal"}},
      {"box", Obstacle::Shape::kBox, {"center_m", "size_m", "rotation_deg"}},
      {"sphere", Obstacle::Shape::kSphere, {"center_m", "radius_m"}},
      {"capsule", Obstacle::Shape::kCapsule, {"from_m", "to_m", "radius_m"}},
      {"mesh", Obstacle::Shape::kMesh, {"mesh", "scale", "rotation_deg", "translation_m"}},
  };
  return s;
}

// Turns about x, then y, then z, in degrees.
Eigen::Matrix3d turn(const Eigen::Vector3d& deg) {
  const Eigen::Vector3d r = deg * (std::numbers::pi / 180.0);
  return (Eigen::AngleAxisd(r.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(r.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(r.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

// A mesh obstacle's triangles (quads split along a diagonal), placed.
std::shared_ptr<const MeshCollider> read_mesh(TableReader& t, const std::string& folder) {
  if (!t.has("mesh")) t.fail("mesh", "a mesh obstacle needs mesh = \"FILE\"");
  const std::string rel = t.text("mesh", "");
  const std::string path = rel.empty() || rel[0] == '/' ? rel : folder + rel;
  const double scale = t.number("scale");
  const Eigen::Matrix3d r = turn(t.vec3("rotation_deg"));
  const Eigen::Vector3d move = t.vec3("translation_m");
  NetMesh raw;
  try {
    // The file's corners joined where they coincide (assimp gives each
    // face its own): a closed mesh is then a solid.
    raw = weld_mesh(read_net_mesh(path, memory_budget_bytes()), 0.0);
  } catch (const std::exception& e) {
    t.fail("mesh", path + ": " + e.what());
  }
  std::vector<Eigen::Vector3d> v(static_cast<std::size_t>(raw.x.cols()));
  for (Eigen::Index k = 0; k < raw.x.cols(); ++k) v[static_cast<std::size_t>(k)] = r * (scale * raw.x.col(k)) + move;
  std::vector<std::array<std::int32_t, 3>> tris;
  for (const auto& f : raw.faces) {
    tris.push_back({f[0], f[1], f[2]});
    if (f[3] >= 0) tris.push_back({f[0], f[2], f[3]});
  }
  return std::make_shared<MeshCollider>(std::move(v), std::move(tris));
}

Obstacle read_one(TableReader& t, const std::string& folder, Scene& scene) {
  Obstacle o;
  if (!t.has("shape")) t.fail("shape", "an obstacle needs a shape: plane, box, sphere, capsule or mesh");
  const std::string shape = t.choice("shape");
  const ShapeKeys* keys = nullptr;
  for (const ShapeKeys& s : shapes())
    if (shape == s.name) keys = &s;
  o.shape = keys->shape;
  o.restitution = t.number("restitution");
  o.friction = t.number("friction");
  scene.view.obstacle_colors.push_back(t.vec3("color"));
  auto need = [&](const char* key) {
    if (!t.has(key)) t.fail(key, std::string("a ") + shape + " obstacle needs " + key);
  };
  switch (o.shape) {
    case Obstacle::Shape::kPlane: {
      need("point_m");
      need("normal");
      o.a = t.vec3("point_m", Eigen::Vector3d::Zero());
      const Eigen::Vector3d n = t.vec3("normal", Eigen::Vector3d::UnitY());
      if (!(n.norm() > 0.0)) t.fail("normal", "a plane's normal must not be zero");
      o.b = n.normalized();
      break;
    }
    case Obstacle::Shape::kBox: {
      need("center_m");
      need("size_m");
      o.a = t.vec3("center_m", Eigen::Vector3d::Zero());
      const Eigen::Vector3d size = t.vec3("size_m", Eigen::Vector3d::Ones());
      if (!(size.minCoeff() > 0.0)) t.fail("size_m", "each of a box's sizes must be positive");
      o.half = 0.5 * size;
      o.rotation = turn(t.vec3("rotation_deg"));
      break;
    }
    case Obstacle::Shape::kSphere:
      need("center_m");
      need("radius_m");
      o.a = t.vec3("center_m", Eigen::Vector3d::Zero());
      o.radius_m = t.number("radius_m", 1.0);
      break;
    case Obstacle::Shape::kCapsule:
      need("from_m");
      need("to_m");
      need("radius_m");
      o.a = t.vec3("from_m", Eigen::Vector3d::Zero());
      o.b = t.vec3("to_m", Eigen::Vector3d::Zero());
      o.radius_m = t.number("radius_m", 1.0);
      break;
    case Obstacle::Shape::kMesh:
      o.mesh = read_mesh(t, folder);
      break;
  }
  // Another shape's keys: checked, then a warning each.
  for (const ShapeKeys& s : shapes())
    for (const std::string& k : s.keys)
      if (t.has(k) && std::find(keys->keys.begin(), keys->keys.end(), k) == keys->keys.end()) {
        t.check(k);
        scene.warnings.push_back(t.location(k) + t.path() + "." + k + " does nothing on a " + shape +
                                 " obstacle; ignored");
      }
  t.finish();
  return o;
}

std::string point_text(const Eigen::Vector3d& p) {
  std::ostringstream o;
  o.precision(4);
  o << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
  return o.str();
}

// A ball that starts in an obstacle, or knots of the net inside one: a
// warning each (the contacts push them out, which is rarely meant).
void warn_starts(Scene& scene) {
  const Model& m = scene.model;
  for (std::size_t k = 0; k < m.obstacles.size(); ++k) {
    const std::string name = "obstacles." + std::to_string(k);
    for (std::size_t b = 0; b < m.throws.size(); ++b) {
      SurfacePoint sp;
      const Throw& th = m.throws[b];
      if (nearest_surface(m.obstacles[k], th.position_m, th.radius_m, &sp))
        scene.warnings.push_back("ball " + std::to_string(b) + " starts at " + point_text(th.position_m) +
                                 (sp.distance < 0.0 ? ", its centre inside " : ", overlapping ") + name +
                                 " (the contact pushes it out)");
    }
    std::size_t inside = 0;
    std::int64_t first = -1;
    for (Eigen::Index p = 0; p < m.rest_position_m.cols(); ++p) {
      if (m.pinned[static_cast<std::size_t>(p)]) continue;  // held where it is: the obstacle may well hold it
      SurfacePoint sp;
      if (nearest_surface(m.obstacles[k], m.rest_position_m.col(p), 0.0, &sp) && sp.distance < 0.0) {
        if (first < 0) first = p;
        ++inside;
      }
    }
    if (inside > 0)
      scene.warnings.push_back(std::to_string(inside) + " of the net's free knots start inside " + name + " (knot " +
                               std::to_string(first) + " at " + point_text(m.rest_position_m.col(first)) +
                               "; the contact pushes them out)");
  }
}

}  // namespace

void read_obstacles(TableReader& root, Scene& scene, const std::string& folder) {
  scene.model.obstacles.clear();
  scene.view.obstacle_colors.clear();
  for (TableReader& t : root.tables("obstacles")) {
    const std::size_t colours = scene.view.obstacle_colors.size();
    t.context().collect([&] { scene.model.obstacles.push_back(read_one(t, folder, scene)); });
    scene.view.obstacle_colors.resize(std::min(colours + 1, scene.model.obstacles.size()));
  }
  if (root.context().error_count() == 0) warn_starts(scene);
}

}  // namespace swish
