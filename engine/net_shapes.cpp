#include "engine/net_shapes.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

namespace swish {

namespace {

// Appends knots to a growing mesh and joins rings of them.
class Weaver {
 public:
  explicit Weaver(NetMesh& m) : m_(m) {}
  std::int32_t knot(const Eigen::Vector3d& p) {
    points_.push_back(p);
    return static_cast<std::int32_t>(points_.size() - 1);
  }
  // A ring of `n` knots of radius r about centre c in the x-z plane.
  std::vector<std::int32_t> ring(const Eigen::Vector3d& c, double r, int n) {
    std::vector<std::int32_t> ids;
    for (int k = 0; k < n; ++k) {
      const double a = 2.0 * std::numbers::pi * k / n;
      ids.push_back(knot(c + Eigen::Vector3d(r * std::cos(a), 0.0, r * std::sin(a))));
    }
    return ids;
  }
  // Quads between two rings of the same count, a's edges running k -> k+1.
  void band(const std::vector<std::int32_t>& a, const std::vector<std::int32_t>& b) {
    const std::size_t n = a.size();
    for (std::size_t k = 0; k < n; ++k) m_.faces.push_back({a[k], a[(k + 1) % n], b[(k + 1) % n], b[k]});
  }
  // Triangles from a ring to one knot, the ring's edges running k+1 -> k
  // (as the next band's quads run them the other way: one turn throughout).
  void fan(const std::vector<std::int32_t>& ring, std::int32_t c, bool outer) {
    const std::size_t n = ring.size();
    for (std::size_t k = 0; k < n; ++k) {
      if (outer)
        m_.faces.push_back({ring[k], ring[(k + 1) % n], c, -1});
      else
        m_.faces.push_back({c, ring[(k + 1) % n], ring[k], -1});
    }
  }
  void finish() {
    m_.x.resize(3, static_cast<Eigen::Index>(points_.size()));
    for (std::size_t k = 0; k < points_.size(); ++k) m_.x.col(static_cast<Eigen::Index>(k)) = points_[k];
  }

 private:
  NetMesh& m_;
  std::vector<Eigen::Vector3d> points_;
};

}  // namespace

NetMesh cylinder_mesh(const NetSpec& spec, KnotSets& sets) {
  const int around = spec.points[0], along = spec.points[1];
  NetMesh m;
  Weaver w(m);
  std::vector<std::int32_t> prev, top;
  const bool tip = spec.bottom_radius_m <= 0.0;
  for (int r = 0; r < along; ++r) {
    const double t = static_cast<double>(r) / (along - 1);
    const Eigen::Vector3d c = spec.origin_m - Eigen::Vector3d(0.0, t * spec.length_m, 0.0);
    if (tip && r == along - 1) {
      const std::int32_t apex = w.knot(c);
      w.fan(prev, apex, true);
      sets.emplace_back("bottom", std::vector<std::int32_t>{apex});
      break;
    }
    std::vector<std::int32_t> ring = w.ring(c, spec.radius_m + t * (spec.bottom_radius_m - spec.radius_m), around);
    if (r == 0) top = ring;
    if (!prev.empty()) w.band(prev, ring);
    prev = std::move(ring);
  }
  sets.insert(sets.begin(), {"top", top});
  if (!tip) {
    sets.emplace_back("bottom", prev);
    if (spec.closed_bottom) {
      // Rings inwards about as far apart as the rings along, then the centre.
      const double slant = std::hypot(spec.length_m, spec.radius_m - spec.bottom_radius_m) / (along - 1);
      const int caps = std::max(1, static_cast<int>(std::lround(spec.bottom_radius_m / slant)));
      const Eigen::Vector3d c = spec.origin_m - Eigen::Vector3d(0.0, spec.length_m, 0.0);
      for (int q = 1; q < caps; ++q) {
        std::vector<std::int32_t> ring = w.ring(c, spec.bottom_radius_m * (1.0 - double(q) / caps), around);
        w.band(prev, ring);
        prev = std::move(ring);
      }
      w.fan(prev, w.knot(c), true);
    }
  }
  w.finish();
  return m;
}

NetMesh disc_mesh(const NetSpec& spec, KnotSets& sets) {
  NetMesh m;
  const Eigen::Vector3d c = spec.origin_m;
  if (spec.disc_layout == DiscLayout::kRings) {
    Weaver w(m);
    const int rings = spec.points[0], spokes = spec.points[1];
    const std::int32_t centre = w.knot(c);
    std::vector<std::int32_t> prev;
    for (int q = 1; q <= rings; ++q) {
      std::vector<std::int32_t> ring = w.ring(c, spec.radius_m * q / rings, spokes);
      if (q == 1)
        w.fan(ring, centre, false);
      else
        w.band(prev, ring);
      prev = std::move(ring);
    }
    w.finish();
    sets.emplace_back("centre", std::vector<std::int32_t>{centre});
    return m;
  }
  // A grid across the diameter, clipped: knots inside the circle, quads
  // whose four corners are, knots in no quad left out.
  const int n = spec.points[0];
  const double h = 2.0 * spec.radius_m / (n - 1), r2 = spec.radius_m * spec.radius_m * (1.0 + 1e-9);
  auto at = [&](int u, int v) -> Eigen::Vector3d {
    return c + Eigen::Vector3d(-spec.radius_m + u * h, 0.0, -spec.radius_m + v * h);
  };
  auto inside = [&](int u, int v) { return (at(u, v) - c).squaredNorm() <= r2; };
  std::vector<std::uint8_t> used(static_cast<std::size_t>(n) * static_cast<std::size_t>(n), 0);
  auto cell = [&](int u, int v) { return static_cast<std::size_t>(u) * static_cast<std::size_t>(n) + v; };
  for (int u = 0; u + 1 < n; ++u)
    for (int v = 0; v + 1 < n; ++v)
      if (inside(u, v) && inside(u + 1, v) && inside(u + 1, v + 1) && inside(u, v + 1))
        used[cell(u, v)] = used[cell(u + 1, v)] = used[cell(u + 1, v + 1)] = used[cell(u, v + 1)] = 1;
  std::vector<std::int32_t> id(used.size(), -1);
  std::vector<Eigen::Vector3d> pts;
  for (int u = 0; u < n; ++u)
    for (int v = 0; v < n; ++v)
      if (used[cell(u, v)]) {
        id[cell(u, v)] = static_cast<std::int32_t>(pts.size());
        pts.push_back(at(u, v));
      }
  for (int u = 0; u + 1 < n; ++u)
    for (int v = 0; v + 1 < n; ++v)
      if (id[cell(u, v)] >= 0 && id[cell(u + 1, v)] >= 0 && id[cell(u + 1, v + 1)] >= 0 && id[cell(u, v + 1)] >= 0 &&
          inside(u, v) && inside(u + 1, v) && inside(u + 1, v + 1) && inside(u, v + 1))
        m.faces.push_back({id[cell(u, v)], id[cell(u + 1, v)], id[cell(u + 1, v + 1)], id[cell(u, v + 1)]});
  m.x.resize(3, static_cast<Eigen::Index>(pts.size()));
  std::int32_t nearest = 0;
  for (std::size_t k = 0; k < pts.size(); ++k) {
    m.x.col(static_cast<Eigen::Index>(k)) = pts[k];
    if ((pts[k] - c).squaredNorm() < (pts[static_cast<std::size_t>(nearest)] - c).squaredNorm())
      nearest = static_cast<std::int32_t>(k);
  }
  sets.emplace_back("centre", std::vector<std::int32_t>{nearest});
  return m;
}

void add_loop_sets(const Eigen::Matrix3Xd& x, const std::vector<std::vector<std::int32_t>>& loops, bool each,
                   KnotSets& sets) {
  std::vector<std::int32_t> border;
  for (const auto& loop : loops) border.insert(border.end(), loop.begin(), loop.end());
  std::sort(border.begin(), border.end());
  border.erase(std::unique(border.begin(), border.end()), border.end());
  sets.emplace_back("border", std::move(border));
  if (!each || loops.empty()) return;
  std::vector<double> height;
  for (std::size_t l = 0; l < loops.size(); ++l) {
    double y = 0.0;
    for (std::int32_t k : loops[l]) y += x(1, k);
    height.push_back(y / static_cast<double>(loops[l].size()));
    sets.emplace_back("loop_" + std::to_string(l), loops[l]);
  }
  // Ties: the first such loop.
  const auto top = std::max_element(height.begin(), height.end()) - height.begin();
  const auto bottom = std::min_element(height.begin(), height.end()) - height.begin();
  sets.emplace_back("top_loop", loops[static_cast<std::size_t>(top)]);
  sets.emplace_back("bottom_loop", loops[static_cast<std::size_t>(bottom)]);
}

}  // namespace swish
