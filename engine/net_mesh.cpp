#include "engine/net_mesh.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

namespace swish {

std::size_t NetMesh::quads() const {
  return static_cast<std::size_t>(std::count_if(faces.begin(), faces.end(), [](const auto& f) { return f[3] >= 0; }));
}

namespace {

int corners(const std::array<std::int32_t, 4>& f) { return f[3] >= 0 ? 4 : 3; }

std::string where(const NetMesh& m, std::int32_t knot) {
  std::ostringstream o;
  o.precision(6);
  o << "knot " << knot << " at (" << m.x(0, knot) << ", " << m.x(1, knot) << ", " << m.x(2, knot) << ")";
  return o.str();
}

std::uint64_t pair_key(std::int32_t a, std::int32_t b) {
  return static_cast<std::uint64_t>(std::min(a, b)) << 32 | static_cast<std::uint64_t>(std::max(a, b));
}

// The mesh's edges, each with the faces it borders (at most two), and each
// knot's edges.
struct Edges {
  struct Edge {
    std::int32_t a, b;  // a < b
    std::int32_t face[2]{-1, -1};
    bool quad = false;  // borders a quad
  };
  std::vector<Edge> list;
  std::vector<std::int32_t> start, at;  // knot k's edges: at[start[k] .. start[k+1])
  bool share_face(std::int32_t e, std::int32_t f) const {
    for (std::int32_t x : list[e].face)
      for (std::int32_t y : list[f].face)
        if (x >= 0 && x == y) return true;
    return false;
  }
  std::int32_t other(std::int32_t e, std::int32_t k) const { return list[e].a == k ? list[e].b : list[e].a; }
};

void check_face(const NetMesh& m, std::size_t f) {
  const auto& c = m.faces[f];
  const int n = corners(c);
  const auto knots = static_cast<std::int32_t>(m.x.cols());
  for (int i = 0; i < n; ++i)
    if (c[i] < 0 || c[i] >= knots)
      throw std::invalid_argument("face " + std::to_string(f) + " names knot " + std::to_string(c[i]) +
                                  " of a mesh with " + std::to_string(knots) + " knots");
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      if (c[i] == c[j])
        throw std::invalid_argument("face " + std::to_string(f) + " has " + where(m, c[i]) +
                                    " twice (a degenerate face; corners closer than net.weld_m are joined)");
  // Area (for a quad, of both halves) against its longest edge squared.
  double longest = 0.0;
  for (int i = 0; i < n; ++i) longest = std::max(longest, (m.x.col(c[i]) - m.x.col(c[(i + 1) % n])).squaredNorm());
  const Eigen::Vector3d e1 = m.x.col(c[1]) - m.x.col(c[0]), e2 = m.x.col(c[2]) - m.x.col(c[0]);
  double area2 = e1.cross(e2).norm();
  if (n == 4) area2 = std::min(area2, e2.cross(m.x.col(c[3]) - m.x.col(c[0])).norm());
  if (!(area2 > 1e-9 * longest))
    throw std::invalid_argument("face " + std::to_string(f) + " (" + where(m, c[0]) +
                                ") has no area: its corners lie on one line (a degenerate " +
                                (n == 4 ? "quad" : "triangle") + ")");
}

Edges find_edges(const NetMesh& m) {
  Edges e;
  std::unordered_map<std::uint64_t, std::int32_t> index;
  index.reserve(m.faces.size() * 3);
  for (std::size_t f = 0; f < m.faces.size(); ++f) {
    check_face(m, f);
    const auto& c = m.faces[f];
    const int n = corners(c);
    for (int i = 0; i < n; ++i) {
      const std::int32_t a = c[i], b = c[(i + 1) % n];
      auto [it, fresh] = index.try_emplace(pair_key(a, b), static_cast<std::int32_t>(e.list.size()));
      if (fresh) e.list.push_back({std::min(a, b), std::max(a, b)});
      Edges::Edge& edge = e.list[static_cast<std::size_t>(it->second)];
      if (edge.face[1] >= 0)
        throw std::invalid_argument("the edge from " + where(m, a) + " to " + where(m, b) +
                                    " borders more than two faces (face " + std::to_string(edge.face[0]) + ", " +
                                    std::to_string(edge.face[1]) + " and " + std::to_string(f) +
                                    "): a non-manifold edge, which no net has");
      edge.face[edge.face[0] < 0 ? 0 : 1] = static_cast<std::int32_t>(f);
      edge.quad = edge.quad || n == 4;
    }
  }
  const auto knots = static_cast<std::size_t>(m.x.cols());
  e.start.assign(knots + 1, 0);
  for (const auto& edge : e.list) {
    ++e.start[static_cast<std::size_t>(edge.a) + 1];
    ++e.start[static_cast<std::size_t>(edge.b) + 1];
  }
  std::partial_sum(e.start.begin(), e.start.end(), e.start.begin());
  e.at.resize(e.list.size() * 2);
  std::vector<std::int32_t> fill(e.start.begin(), e.start.end() - 1);
  for (std::size_t k = 0; k < e.list.size(); ++k)
    for (std::int32_t end : {e.list[k].a, e.list[k].b}) e.at[static_cast<std::size_t>(fill[end]++)] = std::int32_t(k);
  return e;
}

// Springs of one kind as pairs (a < b).
using Pairs = std::vector<std::pair<std::int32_t, std::int32_t>>;

void add_pair(Pairs& p, std::int32_t a, std::int32_t b) { p.emplace_back(std::min(a, b), std::max(a, b)); }

// Bending along the quads' grid lines: at each knot, two of its quad edges
// that share no face and have no other such partner there go straight on.
void grid_bends(const Edges& e, Pairs& out) {
  for (std::size_t k = 0; k + 1 < e.start.size(); ++k) {
    const std::int32_t* first = e.at.data() + e.start[k];
    const auto n = static_cast<std::size_t>(e.start[k + 1] - e.start[k]);
    std::vector<int> partners(n, 0);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j)
        if (e.list[first[i]].quad && e.list[first[j]].quad && !e.share_face(first[i], first[j])) {
          ++partners[i];
          ++partners[j];
        }
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j)
        if (partners[i] == 1 && partners[j] == 1 && e.list[first[i]].quad && e.list[first[j]].quad &&
            !e.share_face(first[i], first[j]))
          add_pair(out, e.other(first[i], std::int32_t(k)), e.other(first[j], std::int32_t(k)));
  }
}

// The corner of triangle `f` that is not on edge (a, b).
std::int32_t far_corner(const std::array<std::int32_t, 4>& f, std::int32_t a, std::int32_t b) {
  for (int i = 0; i < 3; ++i)
    if (f[i] != a && f[i] != b) return f[i];
  return -1;
}

// Each quad's diagonal for its two cells, as the flat net splits them: in a
// checkerboard over the quads (each quad the other colour of the quad it is
// first reached from, breadth first in face order).
std::vector<std::uint8_t> checkerboard(const NetMesh& m, const Edges& e) {
  std::vector<std::int8_t> colour(m.faces.size(), -1);
  std::vector<std::vector<std::int32_t>> next(m.faces.size());
  for (const auto& edge : e.list)
    if (edge.face[1] >= 0) {
      next[edge.face[0]].push_back(edge.face[1]);
      next[edge.face[1]].push_back(edge.face[0]);
    }
  std::vector<std::int32_t> queue;
  for (std::size_t s = 0; s < m.faces.size(); ++s) {
    if (colour[s] >= 0) continue;
    colour[s] = 0;
    queue.assign(1, std::int32_t(s));
    for (std::size_t q = 0; q < queue.size(); ++q)
      for (std::int32_t f : next[queue[q]])
        if (colour[f] < 0) {
          colour[f] = static_cast<std::int8_t>(1 - colour[queue[q]]);
          queue.push_back(f);
        }
  }
  return {colour.begin(), colour.end()};
}

// The open boundary: edges of one face, chained into loops in their faces'
// turn (each boundary edge runs as its face does).
std::vector<std::vector<std::int32_t>> boundary_loops(const NetMesh& m, const Edges& e) {
  std::map<std::int32_t, std::vector<std::int32_t>> from;  // knot -> the boundary edges' next knots
  for (const auto& edge : e.list) {
    if (edge.face[1] >= 0) continue;
    const auto& f = m.faces[static_cast<std::size_t>(edge.face[0])];
    const int n = corners(f);
    for (int i = 0; i < n; ++i)
      if (pair_key(f[i], f[(i + 1) % n]) == pair_key(edge.a, edge.b)) from[f[i]].push_back(f[(i + 1) % n]);
  }
  std::vector<std::vector<std::int32_t>> loops;
  for (auto& [start, nexts] : from) {
    while (!nexts.empty()) {
      std::vector<std::int32_t> loop{start};
      std::int32_t k = start;
      while (true) {
        auto& out = from[k];
        if (out.empty()) break;
        const std::int32_t n = out.front();
        out.erase(out.begin());
        if (n == start) break;
        loop.push_back(n);
        k = n;
      }
      loops.push_back(std::move(loop));
    }
  }
  return loops;
}

// Each kind sorted as the flat net's grid gives them (first knot up,
// second knot down), once each, and none of a kind before it.
void finish(std::array<Pairs, kSpringKinds>& kinds) {
  std::vector<std::uint64_t> earlier;
  for (Pairs& p : kinds) {
    std::sort(p.begin(), p.end(), [](const auto& x, const auto& y) {
      return x.first != y.first ? x.first < y.first : x.second > y.second;
    });
    p.erase(std::unique(p.begin(), p.end()), p.end());
    std::sort(earlier.begin(), earlier.end());
    std::erase_if(p, [&](const auto& q) {
      return std::binary_search(earlier.begin(), earlier.end(), pair_key(q.first, q.second));
    });
    for (const auto& q : p) earlier.push_back(pair_key(q.first, q.second));
  }
}

}  // namespace

WovenMesh weave_mesh(const NetMesh& mesh, FlapKind flaps, const std::array<bool, kSpringKinds>& enabled) {
  if (mesh.faces.empty()) throw std::invalid_argument("the mesh has no faces (a net needs triangles or quads)");
  const Edges e = find_edges(mesh);
  std::array<Pairs, kSpringKinds> kinds;
  Pairs& structural = kinds[0];
  for (const auto& edge : e.list) structural.emplace_back(edge.a, edge.b);
  WovenMesh w;
  const std::vector<std::uint8_t> flip = checkerboard(mesh, e);
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    const auto& c = mesh.faces[f];
    if (c[3] < 0) {
      w.cells.push_back({c[0], c[1], c[2]});
      continue;
    }
    add_pair(kinds[1], c[0], c[2]);
    add_pair(kinds[1], c[1], c[3]);
    if (flip[f]) {
      w.cells.push_back({c[0], c[1], c[3]});
      w.cells.push_back({c[1], c[2], c[3]});
    } else {
      w.cells.push_back({c[0], c[1], c[2]});
      w.cells.push_back({c[0], c[2], c[3]});
    }
  }
  Pairs& flap = kinds[flaps == FlapKind::kShear ? 1 : 2];
  for (const auto& edge : e.list) {
    if (edge.face[1] < 0) continue;
    const auto& f0 = mesh.faces[static_cast<std::size_t>(edge.face[0])];
    const auto& f1 = mesh.faces[static_cast<std::size_t>(edge.face[1])];
    if (f0[3] >= 0 || f1[3] >= 0) continue;
    add_pair(flap, far_corner(f0, edge.a, edge.b), far_corner(f1, edge.a, edge.b));
    ++w.flaps;
  }
  const std::size_t before = kinds[2].size();
  grid_bends(e, kinds[2]);
  w.grid_bends = kinds[2].size() - before;
  for (int k = 0; k < kSpringKinds; ++k)
    if (!enabled[static_cast<std::size_t>(k)]) kinds[static_cast<std::size_t>(k)].clear();
  finish(kinds);
  for (int k = 0; k < kSpringKinds; ++k) {
    SpringSet& s = w.springs[static_cast<std::size_t>(k)];
    for (const auto& [a, b] : kinds[static_cast<std::size_t>(k)]) {
      s.i.push_back(a);
      s.j.push_back(b);
      s.rest_m.push_back((mesh.x.col(a) - mesh.x.col(b)).norm());
    }
  }
  w.loops = boundary_loops(mesh, e);
  return w;
}

NetMesh weld_mesh(const NetMesh& raw, double weld_m, std::size_t* dropped) {
  const auto n = static_cast<std::size_t>(raw.x.cols());
  for (std::size_t f = 0; f < raw.faces.size(); ++f)
    for (int i = 0; i < corners(raw.faces[f]); ++i)
      if (raw.faces[f][i] < 0 || static_cast<std::size_t>(raw.faces[f][i]) >= n)
        throw std::invalid_argument("face " + std::to_string(f) + " names vertex " + std::to_string(raw.faces[f][i]) +
                                    " of a mesh with " + std::to_string(n) + " vertices");
  // Each vertex joins the first earlier one within weld_m (found in the
  // cells of a grid weld_m wide), or starts a knot of its own.
  std::vector<std::int32_t> rep(n, -1);
  const double cell = weld_m > 0.0 ? weld_m : 1.0;
  std::map<std::array<std::int64_t, 3>, std::vector<std::int32_t>> grid;
  auto key = [&](const Eigen::Vector3d& p, int dx, int dy, int dz) {
    return std::array<std::int64_t, 3>{static_cast<std::int64_t>(std::floor(p.x() / cell)) + dx,
                                       static_cast<std::int64_t>(std::floor(p.y() / cell)) + dy,
                                       static_cast<std::int64_t>(std::floor(p.z() / cell)) + dz};
  };
  std::vector<std::int32_t> firsts;
  for (std::size_t v = 0; v < n; ++v) {
    const Eigen::Vector3d p = raw.x.col(static_cast<Eigen::Index>(v));
    for (int dx = -1; dx <= 1 && rep[v] < 0; ++dx)
      for (int dy = -1; dy <= 1 && rep[v] < 0; ++dy)
        for (int dz = -1; dz <= 1 && rep[v] < 0; ++dz) {
          auto it = grid.find(key(p, dx, dy, dz));
          if (it == grid.end()) continue;
          for (std::int32_t q : it->second)
            if ((raw.x.col(q) - p).norm() <= weld_m) {
              rep[v] = q;
              break;
            }
        }
    if (rep[v] >= 0) continue;
    rep[v] = static_cast<std::int32_t>(v);
    grid[key(p, 0, 0, 0)].push_back(static_cast<std::int32_t>(v));
    firsts.push_back(static_cast<std::int32_t>(v));
  }
  // Knots in faces only, numbered by position.
  std::vector<std::uint8_t> used(n, 0);
  for (const auto& f : raw.faces)
    for (int i = 0; i < corners(f); ++i) used[static_cast<std::size_t>(rep[static_cast<std::size_t>(f[i])])] = 1;
  std::erase_if(firsts, [&](std::int32_t v) { return !used[static_cast<std::size_t>(v)]; });
  std::sort(firsts.begin(), firsts.end(), [&](std::int32_t a, std::int32_t b) {
    for (int d = 0; d < 3; ++d)
      if (raw.x(d, a) != raw.x(d, b)) return raw.x(d, a) < raw.x(d, b);
    return a < b;
  });
  std::vector<std::int32_t> number(n, -1);
  NetMesh out;
  out.x.resize(3, static_cast<Eigen::Index>(firsts.size()));
  for (std::size_t k = 0; k < firsts.size(); ++k) {
    number[static_cast<std::size_t>(firsts[k])] = static_cast<std::int32_t>(k);
    out.x.col(static_cast<Eigen::Index>(k)) = raw.x.col(firsts[k]);
  }
  if (dropped) *dropped = n - firsts.size();
  for (const auto& f : raw.faces) {
    const int c = corners(f);
    std::array<std::int32_t, 4> g{-1, -1, -1, -1};
    for (int i = 0; i < c; ++i) g[i] = number[static_cast<std::size_t>(rep[static_cast<std::size_t>(f[i])])];
    const auto lowest = std::min_element(g.begin(), g.begin() + c) - g.begin();
    std::rotate(g.begin(), g.begin() + lowest, g.begin() + c);
    out.faces.push_back(g);
  }
  std::sort(out.faces.begin(), out.faces.end());
  return out;
}

}  // namespace swish
