#pragma once
// Static obstacles beside the ground and the frame (a backboard, a pole, a
// wall, a ramp): a plane, a box, a sphere, a capsule or a triangle mesh,
// each with its own restitution and friction. One query serves every
// consumer: the nearest point of its surface to a point, within a reach.

#include <Eigen/Core>
#include <array>
#include <memory>
#include <vector>

namespace swish {

class MeshCollider;

struct Obstacle {
  enum class Shape { kPlane, kBox, kSphere, kCapsule, kMesh };
  Shape shape = Shape::kPlane;
  // plane: a point on it and its normal (unit; the solid side is behind
  // it); box: its centre, half sizes along its own axes and the rotation
  // from them to the world's; sphere: its centre and radius; capsule: its
  // axis a-b and radius; mesh: its triangles (two-sided: a surface).
  Eigen::Vector3d a = Eigen::Vector3d::Zero(), b = Eigen::Vector3d::Zero();
  Eigen::Vector3d half = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  double radius_m = 0.0;
  std::shared_ptr<const MeshCollider> mesh;
  double restitution = 0.5, friction = 0.3;
};

// The nearest point of an obstacle's surface to a point p.
struct SurfacePoint {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitY();  // out of the obstacle, towards p
  double distance = 0.0;                              // from p along the normal; negative: p is inside
};

// The surface point nearest to p when p is within `reach` of the surface
// (or inside the solid); false otherwise.
bool nearest_surface(const Obstacle& o, const Eigen::Vector3d& p, double reach, SurfacePoint* out,
                     std::int64_t* visited = nullptr);

// The obstacle's axis-aligned bounds (a plane's are unbounded).
void obstacle_bounds(const Obstacle& o, Eigen::Vector3d* lo, Eigen::Vector3d* hi);

// A triangle mesh for collisions, with a bounding-volume hierarchy over its
// triangles (median splits of their centres, 4 triangles a leaf): a query
// visits the nodes whose boxes come within reach only, so its cost grows
// with the log of the triangles. A closed mesh (every edge between two
// triangles, turned alike) is a solid: which side of it a point is on
// comes from the angle-weighted pseudonormal of the nearest face, edge or
// vertex (Baerentzen and Aanaes 2005), and a point inside is pushed out. An
// open mesh is a surface with two sides, each outside.
class MeshCollider {
 public:
  MeshCollider(std::vector<Eigen::Vector3d> vertices, std::vector<std::array<std::int32_t, 3>> triangles);
  // `visited`, when given, counts the hierarchy's nodes the query opened.
  bool nearest(const Eigen::Vector3d& p, double reach, SurfacePoint* out, std::int64_t* visited = nullptr) const;
  const std::vector<Eigen::Vector3d>& vertices() const { return v_; }
  const std::vector<std::array<std::int32_t, 3>>& triangles() const { return t_; }
  bool closed() const { return closed_; }
  Eigen::Vector3d lo() const { return nodes_.empty() ? Eigen::Vector3d::Zero() : nodes_[0].lo; }
  Eigen::Vector3d hi() const { return nodes_.empty() ? Eigen::Vector3d::Zero() : nodes_[0].hi; }

 private:
  struct Node {
    Eigen::Vector3d lo = Eigen::Vector3d::Zero(), hi = Eigen::Vector3d::Zero();
    std::int32_t first = 0, count = 0;  // a leaf's triangles: order_[first .. first + count)
    std::int32_t left = -1, right = -1;
  };
  std::int32_t build(std::int32_t first, std::int32_t count);
  void find_pseudonormals();
  // The outward normal of triangle t's feature nearest to a point, given
  // its barycentric weights there (a zero weight: an edge or a vertex).
  Eigen::Vector3d pseudonormal(std::int32_t t, const Eigen::Vector3d& w) const;
  std::vector<Eigen::Vector3d> v_;
  bool closed_ = false;
  std::vector<Eigen::Vector3d> face_n_, vertex_n_;
  std::vector<std::array<Eigen::Vector3d, 3>> edge_n_;  // per triangle: edges (0 1), (1 2), (2 0)
  std::vector<std::array<std::int32_t, 3>> t_;
  std::vector<std::int32_t> order_;
  std::vector<Node> nodes_;
};

}  // namespace swish
