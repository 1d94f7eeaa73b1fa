#include "engine/contacts/obstacle.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>

#include "engine/geometry.hpp"

namespace swish {

namespace {

// A point at distance d (signed) from a surface point q with outward normal n.
bool found(const Vec3& q, const Vec3& n, double d, double reach, SurfacePoint* out) {
  if (d >= reach) return false;
  *out = {q, n, d};
  return true;
}

// Round surfaces about a centre c: a sphere, a capsule's nearest axis point.
bool round(const Vec3& c, double r, const Vec3& p, double reach, const Vec3& fallback, SurfacePoint* out) {
  const Vec3 d = p - c;
  const double len = d.norm();
  const Vec3 n = len > 0.0 ? Vec3(d / len) : fallback;
  return found(c + r * n, n, len - r, reach, out);
}

bool box(const Obstacle& o, const Vec3& p, double reach, SurfacePoint* out) {
  const Vec3 local = o.rotation.transpose() * (p - o.a);
  const Vec3 clamped = local.cwiseMax(-o.half).cwiseMin(o.half);
  if (clamped != local) {
    // Outside: the nearest point is the clamped one.
    const Vec3 d = local - clamped;
    const double len = d.norm();
    return found(o.a + o.rotation * clamped, o.rotation * (d / len), len, reach, out);
  }
  // Inside: out through the nearest face.
  int axis = 0;
  double depth = std::numeric_limits<double>::infinity(), sign = 1.0;
  for (int k = 0; k < 3; ++k)
    for (double s : {1.0, -1.0}) {
      const double gap = o.half[k] - s * local[k];
      if (gap < depth) {
        depth = gap;
        axis = k;
        sign = s;
      }
    }
  Vec3 q = local;
  q[axis] = sign * o.half[axis];
  Vec3 n = Vec3::Zero();
  n[axis] = sign;
  return found(o.a + o.rotation * q, o.rotation * n, -depth, reach, out);
}

}  // namespace

bool nearest_surface(const Obstacle& o, const Vec3& p, double reach, SurfacePoint* out, std::int64_t* visited) {
  switch (o.shape) {
    case Obstacle::Shape::kPlane: {
      const double d = (p - o.a).dot(o.b);
      return found(p - d * o.b, o.b, d, reach, out);
    }
    case Obstacle::Shape::kBox:
      return box(o, p, reach, out);
    case Obstacle::Shape::kSphere:
      return round(o.a, o.radius_m, p, reach, Vec3::UnitY(), out);
    case Obstacle::Shape::kCapsule:
      return round(o.a + closest_on_segment(o.a, o.b, p) * (o.b - o.a), o.radius_m, p, reach, Vec3::UnitY(), out);
    case Obstacle::Shape::kMesh:
      return o.mesh && o.mesh->nearest(p, reach, out, visited);
  }
  return false;
}

void obstacle_bounds(const Obstacle& o, Vec3* lo, Vec3* hi) {
  const double inf = std::numeric_limits<double>::infinity();
  switch (o.shape) {
    case Obstacle::Shape::kPlane:
      *lo = Vec3::Constant(-inf);
      *hi = Vec3::Constant(inf);
      return;
    case Obstacle::Shape::kBox: {
      const Vec3 e = o.rotation.cwiseAbs() * o.half;
      *lo = o.a - e;
      *hi = o.a + e;
      return;
    }
    case Obstacle::Shape::kSphere:
      *lo = o.a.array() - o.radius_m;
      *hi = o.a.array() + o.radius_m;
      return;
    case Obstacle::Shape::kCapsule:
      *lo = o.a.cwiseMin(o.b).array() - o.radius_m;
      *hi = o.a.cwiseMax(o.b).array() + o.radius_m;
      return;
    case Obstacle::Shape::kMesh:
      *lo = o.mesh ? o.mesh->lo() : Vec3::Zero();
      *hi = o.mesh ? o.mesh->hi() : Vec3::Zero();
      return;
  }
}

MeshCollider::MeshCollider(std::vector<Vec3> vertices, std::vector<std::array<std::int32_t, 3>> triangles)
    : v_(std::move(vertices)), t_(std::move(triangles)) {
  order_.resize(t_.size());
  std::iota(order_.begin(), order_.end(), 0);
  nodes_.reserve(2 * t_.size() / 4 + 1);
  if (!t_.empty()) build(0, static_cast<std::int32_t>(t_.size()));
  find_pseudonormals();
}

void MeshCollider::find_pseudonormals() {
  // Closed and turned alike: each directed edge once, its reverse once.
  std::map<std::pair<std::int32_t, std::int32_t>, std::int32_t> directed;
  for (std::size_t t = 0; t < t_.size(); ++t)
    for (int k = 0; k < 3; ++k) ++directed[{t_[t][k], t_[t][(k + 1) % 3]}];
  closed_ = !t_.empty();
  for (const auto& [e, count] : directed) {
    const auto back = directed.find({e.second, e.first});
    if (count != 1 || back == directed.end() || back->second != 1) closed_ = false;
  }
  if (!closed_) return;
  // Turned inwards (a negative volume): every normal the other way.
  double volume = 0.0;
  for (const auto& tri : t_) volume += v_[tri[0]].dot(v_[tri[1]].cross(v_[tri[2]]));
  const double out = volume < 0.0 ? -1.0 : 1.0;
  face_n_.resize(t_.size());
  vertex_n_.assign(v_.size(), Vec3::Zero());
  std::map<std::pair<std::int32_t, std::int32_t>, Vec3> edge;
  for (std::size_t t = 0; t < t_.size(); ++t) {
    const auto& tri = t_[t];
    face_n_[t] = out * (v_[tri[1]] - v_[tri[0]]).cross(v_[tri[2]] - v_[tri[0]]).normalized();
    for (int k = 0; k < 3; ++k) {
      const Vec3 a = v_[tri[(k + 1) % 3]] - v_[tri[k]], b = v_[tri[(k + 2) % 3]] - v_[tri[k]];
      const double angle = std::atan2(a.cross(b).norm(), a.dot(b));
      vertex_n_[tri[k]] += angle * face_n_[t];
      const auto key = std::minmax(tri[k], tri[(k + 1) % 3]);
      edge[{key.first, key.second}] += face_n_[t];
    }
  }
  edge_n_.resize(t_.size());
  for (std::size_t t = 0; t < t_.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const auto key = std::minmax(t_[t][k], t_[t][(k + 1) % 3]);
      edge_n_[t][k] = edge[{key.first, key.second}];
    }
}

Vec3 MeshCollider::pseudonormal(std::int32_t t, const Vec3& w) const {
  const auto ti = static_cast<std::size_t>(t);
  const int zeros = int(w[0] == 0.0) + int(w[1] == 0.0) + int(w[2] == 0.0);
  if (zeros == 2) {
    for (int k = 0; k < 3; ++k)
      if (w[k] != 0.0) return vertex_n_[static_cast<std::size_t>(t_[ti][k])];
  }
  if (zeros == 1) {
    // Zero at k: the edge of the other two, (k+1, k+2), which is edge index k+1.
    for (int k = 0; k < 3; ++k)
      if (w[k] == 0.0) return edge_n_[ti][(k + 1) % 3];
  }
  return face_n_[ti];
}

std::int32_t MeshCollider::build(std::int32_t first, std::int32_t count) {
  const auto index = static_cast<std::int32_t>(nodes_.size());
  nodes_.push_back({});
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (std::int32_t k = first; k < first + count; ++k)
    for (std::int32_t c : t_[static_cast<std::size_t>(order_[static_cast<std::size_t>(k)])]) {
      lo = lo.cwiseMin(v_[static_cast<std::size_t>(c)]);
      hi = hi.cwiseMax(v_[static_cast<std::size_t>(c)]);
    }
  nodes_[static_cast<std::size_t>(index)].lo = lo;
  nodes_[static_cast<std::size_t>(index)].hi = hi;
  if (count <= 4) {
    nodes_[static_cast<std::size_t>(index)].first = first;
    nodes_[static_cast<std::size_t>(index)].count = count;
    return index;
  }
  // Split at the median centre along the box's longest axis.
  int axis = 0;
  (hi - lo).maxCoeff(&axis);
  auto centre = [&](std::int32_t t) {
    const auto& tri = t_[static_cast<std::size_t>(t)];
    return v_[static_cast<std::size_t>(tri[0])][axis] + v_[static_cast<std::size_t>(tri[1])][axis] +
           v_[static_cast<std::size_t>(tri[2])][axis];
  };
  const auto begin = order_.begin() + first, mid = begin + count / 2, end = begin + count;
  std::nth_element(begin, mid, end, [&](std::int32_t x, std::int32_t y) {
    const double cx = centre(x), cy = centre(y);
    return cx != cy ? cx < cy : x < y;
  });
  const std::int32_t left = build(first, count / 2);
  const std::int32_t right = build(first + count / 2, count - count / 2);
  nodes_[static_cast<std::size_t>(index)].left = left;
  nodes_[static_cast<std::size_t>(index)].right = right;
  return index;
}

bool MeshCollider::nearest(const Vec3& p, double reach, SurfacePoint* out, std::int64_t* visited) const {
  if (nodes_.empty()) return false;
  // Depth first, nearer child first, pruning boxes farther than the best.
  double best = reach;
  bool any = false;
  std::int32_t best_t = -1;
  Vec3 best_w = Vec3::Zero();
  // A closed mesh's inside is found from the nearest point too: a point
  // deeper in than `reach` from every face is not near it.
  std::int32_t stack[128];
  int top = 0;
  stack[top++] = 0;
  auto box_distance = [&](const Node& n) { return (p - p.cwiseMax(n.lo).cwiseMin(n.hi)).norm(); };
  while (top > 0) {
    const Node& n = nodes_[static_cast<std::size_t>(stack[--top])];
    if (visited) ++*visited;
    if (box_distance(n) >= best) continue;
    if (n.left < 0) {
      for (std::int32_t k = n.first; k < n.first + n.count; ++k) {
        const std::int32_t t = order_[static_cast<std::size_t>(k)];
        const auto& tri = t_[static_cast<std::size_t>(t)];
        const Vec3 &a = v_[static_cast<std::size_t>(tri[0])], &b = v_[static_cast<std::size_t>(tri[1])],
                   &c = v_[static_cast<std::size_t>(tri[2])];
        const Vec3 w = closest_on_triangle(a, b, c, p);
        const Vec3 q = w[0] * a + w[1] * b + w[2] * c;
        const double d = (p - q).norm();
        // The first of equals (the visit's order is fixed by the hierarchy).
        if (d < best) {
          Vec3 normal = d > 0.0 ? Vec3((p - q) / d) : Vec3((b - a).cross(c - a).normalized());
          best = d;
          *out = {q, normal, d};
          any = true;
          best_t = t;
          best_w = w;
        }
      }
      continue;
    }
    const Node &l = nodes_[static_cast<std::size_t>(n.left)], &r = nodes_[static_cast<std::size_t>(n.right)];
    const bool left_first = box_distance(l) <= box_distance(r);
    stack[top++] = left_first ? n.right : n.left;
    stack[top++] = left_first ? n.left : n.right;
  }
  if (any && closed_) {
    const Vec3 pn = pseudonormal(best_t, best_w);
    if ((p - out->point).dot(pn) < 0.0) {
      // Inside: the normal out of the solid is from p to its surface.
      out->distance = -out->distance;
      out->normal = out->distance < 0.0 ? Vec3(-out->normal) : Vec3(pn.normalized());
    } else if (out->distance == 0.0) {
      out->normal = pn.normalized();
    }
  }
  return any;
}

}  // namespace swish
