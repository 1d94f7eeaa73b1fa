#include "engine/net_builder.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <unordered_set>

#include "engine/net_shapes.hpp"

namespace swish {

namespace {

// Collects springs of each kind once per particle pair, in insertion order.
class SpringCollector {
 public:
  SpringCollector(const Eigen::Matrix3Xd& x, const NetSpec& spec) : x_(x), spec_(spec) {
    for (int k = 0; k < kSpringKinds; ++k) {
      out_[k].stiffness_n_m = spec.springs[k].stiffness_n_m;
      out_[k].damper_n_s_m = spec.springs[k].damper_n_s_m;
    }
  }
  void add(SpringKind kind, int a, int b) {
    const int k = static_cast<int>(kind);
    if (!spec_.springs[k].enabled || a < 0 || b < 0 || a == b) return;
    const auto lo = static_cast<std::uint64_t>(std::min(a, b));
    const auto hi = static_cast<std::uint64_t>(std::max(a, b));
    if (!seen_.insert(lo << 32 | hi).second) return;
    out_[k].i.push_back(a);
    out_[k].j.push_back(b);
    out_[k].rest_m.push_back((x_.col(a) - x_.col(b)).norm());
  }
  // Two triangles for the grid cell a-b-c-d (in order round it), if all
  // exist, split along a-c, or along b-d when `flip`. Flipped in a
  // checkerboard, every knot's fan of triangles is symmetric about the grid's
  // axes (4 or 8 of them): split all one way, a ball pressed on a knot felt
  // the cells lean along the diagonal and rolled off along it.
  void cell(int a, int b, int c, int d, bool flip) {
    if (a < 0 || b < 0 || c < 0 || d < 0) return;
    if (flip) {
      cells_.push_back({a, b, d});
      cells_.push_back({b, c, d});
    } else {
      cells_.push_back({a, b, c});
      cells_.push_back({a, c, d});
    }
  }
  std::array<SpringSet, kSpringKinds> take() { return std::move(out_); }
  std::vector<std::array<std::int32_t, 3>> take_cells() { return std::move(cells_); }

 private:
  const Eigen::Matrix3Xd& x_;
  const NetSpec& spec_;
  std::unordered_set<std::uint64_t> seen_;
  std::array<SpringSet, kSpringKinds> out_;
  std::vector<std::array<std::int32_t, 3>> cells_;
};

// Weaves a 2-D grid of particle ids (nu x nv, -1 where absent) into springs.
template <typename Id>
void weave(SpringCollector& c, int nu, int nv, Id id) {
  for (int u = 0; u < nu; ++u)
    for (int v = 0; v < nv; ++v) {
      const int p = id(u, v);
      if (p < 0) continue;
      if (u + 1 < nu) c.add(SpringKind::kStructural, p, id(u + 1, v));
      if (v + 1 < nv) c.add(SpringKind::kStructural, p, id(u, v + 1));
      if (u + 1 < nu && v + 1 < nv) {
        c.add(SpringKind::kShear, p, id(u + 1, v + 1));
        c.cell(p, id(u + 1, v), id(u + 1, v + 1), id(u, v + 1), (u + v) % 2 != 0);
      }
      if (u + 1 < nu && v >= 1) c.add(SpringKind::kShear, p, id(u + 1, v - 1));
      if (u + 2 < nu) c.add(SpringKind::kBending, p, id(u + 2, v));
      if (v + 2 < nv) c.add(SpringKind::kBending, p, id(u, v + 2));
    }
}

void check_grid(const NetSpec& s) {
  for (int a = 0; a < 3; ++a) {
    if (s.shape == NetShape::kFlat && a == 1) continue;
    if (s.points[a] < 2) throw std::invalid_argument("points: need at least 2 grid points per axis");
    if (!(s.size_m[a] > 0.0)) throw std::invalid_argument("size_m: must be positive");
  }
}

void check_round(const NetSpec& s) {
  if (!(s.radius_m > 0.0)) throw std::invalid_argument("radius_m: must be positive");
  if (s.shape == NetShape::kCylinder) {
    if (s.points[0] < 3) throw std::invalid_argument("points: a cylinder needs at least 3 knots around");
    if (s.points[1] < 2) throw std::invalid_argument("points: a cylinder needs at least 2 rings");
    if (!(s.length_m > 0.0)) throw std::invalid_argument("length_m: must be positive");
    if (!(s.bottom_radius_m >= 0.0)) throw std::invalid_argument("bottom_radius_m: must not be negative");
    if (s.closed_bottom && s.bottom_radius_m <= 0.0)
      throw std::invalid_argument("closed_bottom: a cone (bottom_radius_m = 0) is closed already");
  } else if (s.disc_layout == DiscLayout::kRings) {
    if (s.points[0] < 1) throw std::invalid_argument("points: a disc needs at least 1 ring");
    if (s.points[1] < 3) throw std::invalid_argument("points: a disc needs at least 3 spokes");
  } else if (s.points[0] < 3) {
    throw std::invalid_argument("points: a disc on a grid needs at least 3 knots across");
  }
}

void check_spec(const NetSpec& s) {
  if (s.shape == NetShape::kBox || s.shape == NetShape::kFlat) check_grid(s);
  if (s.shape == NetShape::kCylinder || s.shape == NetShape::kDisc) check_round(s);
  if (s.total_mass_kg <= 0.0 && !(s.particle_mass_kg > 0.0))
    throw std::invalid_argument("particle_mass_kg: must be positive");
  if (s.shape == NetShape::kMesh) return;  // its loops' names: the build checks them
  const std::vector<std::string>& names = pin_names(s.shape);
  for (const auto& p : s.pins)
    if (std::find(names.begin(), names.end(), p) == names.end())
      throw std::invalid_argument("pins: unknown pin set \"" + p + "\"");
  if (s.shape != NetShape::kBox) return;
  for (const auto& f : s.faces) {
    const auto& faces = face_names();
    if (std::find(faces.begin(), faces.end(), f) == faces.end())
      throw std::invalid_argument("faces: unknown face \"" + f + "\"");
  }
}

bool contains(const std::vector<std::string>& v, const char* s) { return std::find(v.begin(), v.end(), s) != v.end(); }

void finish_masses(const NetSpec& spec, NetGeometry& g) {
  const auto n = g.x.cols();
  if (n == 0) throw std::invalid_argument("the net has no particles");
  const double m = spec.total_mass_kg > 0.0 ? spec.total_mass_kg / static_cast<double>(n) : spec.particle_mass_kg;
  g.mass_kg = Eigen::VectorXd::Constant(n, m);
}

// The knots a selector takes, in order.
std::vector<std::int32_t> select(const PinSelector& s, const Eigen::Matrix3Xd& x) {
  std::vector<std::int32_t> out;
  const auto n = static_cast<std::int32_t>(x.cols());
  switch (s.kind) {
    case PinSelector::Kind::kKnots:
      for (std::int32_t k : s.knots)
        if (k >= 0 && k < n) out.push_back(k);
      break;
    case PinSelector::Kind::kBox:
      for (std::int32_t k = 0; k < n; ++k)
        if ((x.col(k).array() >= s.lo.array()).all() && (x.col(k).array() <= s.hi.array()).all()) out.push_back(k);
      break;
    case PinSelector::Kind::kNearest: {
      std::vector<std::pair<double, std::int32_t>> d;
      d.reserve(static_cast<std::size_t>(n));
      for (std::int32_t k = 0; k < n; ++k) d.emplace_back((x.col(k) - s.point).squaredNorm(), k);
      const auto take = std::min<std::size_t>(d.size(), static_cast<std::size_t>(std::max(s.count, 0)));
      std::partial_sort(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(take), d.end());
      for (std::size_t i = 0; i < take; ++i) out.push_back(d[i].second);
      break;
    }
  }
  return out;
}

// Pins: the named sets the spec names, and what its selectors take.
void pin(const NetSpec& spec, NetGeometry& g) {
  g.pinned.assign(static_cast<std::size_t>(g.x.cols()), 0);
  for (const auto& [name, knots] : g.sets)
    if (contains(spec.pins, name.c_str()))
      for (std::int32_t k : knots) g.pinned[static_cast<std::size_t>(k)] = 1;
  for (const PinSelector& s : spec.selectors) {
    const std::vector<std::int32_t> knots = select(s, g.x);
    g.selected.push_back(knots.size());
    for (std::int32_t k : knots) g.pinned[static_cast<std::size_t>(k)] = 1;
  }
}

// Which faces a box has: x-, x+, y-, y+, z-, z+.
std::array<bool, 6> present_faces(const NetSpec& spec) {
  std::array<bool, 6> face{};
  for (int f = 0; f < 6; ++f) face[f] = contains(spec.faces, face_names()[f].c_str());
  return face;
}

// The ids of a box net's knots, which lie on its faces only: for each grid
// row (i, j) either the whole row of nz points exists (the row lies on an x
// or y face) or only its ends on the z faces. Memory is one entry per row,
// nx * ny, never nx * ny * nz; ids follow the order of (i, j, k).
class BoxIds {
 public:
  BoxIds(const std::array<int, 3>& n, const std::array<bool, 6>& face) : nx_(n[0]), ny_(n[1]), nz_(n[2]), face_(face) {
    start_.resize(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_));
    std::int64_t next = 0;
    for (int i = 0; i < nx_; ++i)
      for (int j = 0; j < ny_; ++j) {
        start_[row(i, j)] = next;
        next += full(i, j) ? nz_ : int(face_[4]) + int(face_[5]);
      }
    count_ = next;
  }
  std::int64_t count() const { return count_; }
  // The next k after k worth visiting in row (i, j): interior points of a
  // row that only has its ends are skipped.
  int next_k(int i, int j, int k) const { return full(i, j) || k == nz_ - 1 ? k + 1 : nz_ - 1; }
  // The id of grid point (i, j, k), or -1 where no face has it.
  int operator()(int i, int j, int k) const {
    const std::int64_t s = start_[row(i, j)];
    if (full(i, j)) return static_cast<int>(s + k);
    if (k == 0 && face_[4]) return static_cast<int>(s);
    if (k == nz_ - 1 && face_[5]) return static_cast<int>(s + (face_[4] ? 1 : 0));
    return -1;
  }

 private:
  std::size_t row(int i, int j) const {
    return static_cast<std::size_t>(i) * static_cast<std::size_t>(ny_) + static_cast<std::size_t>(j);
  }
  bool full(int i, int j) const {
    return (face_[0] && i == 0) || (face_[1] && i == nx_ - 1) || (face_[2] && j == 0) || (face_[3] && j == ny_ - 1);
  }
  int nx_, ny_, nz_;
  std::array<bool, 6> face_;
  std::vector<std::int64_t> start_;
  std::int64_t count_ = 0;
};

// Legs for a flat net's frame: one straight down to `floor_y` from each
// distinct end of the bars, after them (the bars keep their indices); an end
// at or below the floor gets none.
void add_legs(std::vector<Capsule>& capsules, double floor_y) {
  std::vector<Eigen::Vector3d> ends;
  const std::size_t bars = capsules.size();
  for (std::size_t k = 0; k < bars; ++k)
    for (const Eigen::Vector3d& e : {capsules[k].a, capsules[k].b}) {
      if (e.y() <= floor_y || std::find(ends.begin(), ends.end(), e) != ends.end()) continue;
      ends.push_back(e);
      capsules.push_back({Eigen::Vector3d(e.x(), floor_y, e.z()), e, capsules[k].radius_m});
    }
}

// A box edge's name: its two fixed ends in x, y, z order ("x-y+").
std::string box_edge_name(int axis, int ea, int eb) {
  const int oa = (axis + 1) % 3, ob = (axis + 2) % 3;
  const char* xyz = "xyz";
  std::string a = std::string(1, xyz[oa]) + (ea ? "+" : "-"), b = std::string(1, xyz[ob]) + (eb ? "+" : "-");
  return oa < ob ? a + b : b + a;
}

// Whether the spec lets `name` have a bar (no list: every pinned edge).
bool framed(const NetSpec& spec, const std::string& name) {
  return spec.frame_edges.empty() || contains(spec.frame_edges, name.c_str());
}

// The frame of a box: a capsule along each of its 12 edges whose points all
// exist and are pinned (of those frame_edges names); vertical edges reach
// down by the leg extension.
void add_box_frame(const NetSpec& spec, const BoxIds& at, NetGeometry& g) {
  const int N[3] = {spec.points[0], spec.points[1], spec.points[2]};
  for (int axis = 0; axis < 3; ++axis) {
    const int oa = (axis + 1) % 3, ob = (axis + 2) % 3;
    for (int ea = 0; ea < 2; ++ea)
      for (int eb = 0; eb < 2; ++eb) {
        if (!framed(spec, box_edge_name(axis, ea, eb))) continue;
        bool all = true;
        int first = -1, last = -1;
        for (int t = 0; t < N[axis]; ++t) {
          int idx[3];
          idx[axis] = t;
          idx[oa] = ea ? N[oa] - 1 : 0;
          idx[ob] = eb ? N[ob] - 1 : 0;
          const int p = at(idx[0], idx[1], idx[2]);
          if (p < 0 || !g.pinned[static_cast<std::size_t>(p)]) {
            all = false;
            break;
          }
          if (first < 0) first = p;
          last = p;
        }
        if (!all) continue;
        Capsule cap{g.x.col(first), g.x.col(last), spec.frame_radius_m};
        if (axis == 1) cap.a.y() -= spec.frame_leg_extension_m;
        g.capsules.push_back(cap);
      }
  }
}

NetGeometry build_box(const NetSpec& spec) {
  const int nx = spec.points[0], ny = spec.points[1], nz = spec.points[2];
  const int N[3] = {nx, ny, nz};
  const std::array<bool, 6> face = present_faces(spec);
  if (spec.faces.empty()) throw std::invalid_argument("faces: a box net needs at least one face");
  const BoxIds at(spec.points, face);
  if (at.count() > std::numeric_limits<std::int32_t>::max())
    throw std::invalid_argument("points: more knots than a 32-bit index holds");

  std::vector<Eigen::Vector3d> pos;
  pos.reserve(static_cast<std::size_t>(at.count()));
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j)
      for (int k = 0; k < nz; k = at.next_k(i, j, k)) {
        if (at(i, j, k) < 0) continue;
        const int idx[3] = {i, j, k};
        Eigen::Vector3d p;
        for (int a = 0; a < 3; ++a) p[a] = spec.origin_m[a] + (idx[a] - N[a] / 2) * spec.size_m[a] / (N[a] - 1);
        pos.push_back(p);
      }
  NetGeometry g;
  g.x.resize(3, static_cast<Eigen::Index>(pos.size()));
  for (std::size_t p = 0; p < pos.size(); ++p) g.x.col(static_cast<Eigen::Index>(p)) = pos[p];
  finish_masses(spec, g);

  // Sets: the planes a point lies on decide which it belongs to.
  g.sets = {{"top_rim", {}}, {"vertical_edges", {}}, {"edges", {}}};
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j)
      for (int k = 0; k < nz; k = at.next_k(i, j, k)) {
        const int p = at(i, j, k);
        if (p < 0) continue;
        const bool xe = i == 0 || i == nx - 1, ye = j == 0 || j == ny - 1, ze = k == 0 || k == nz - 1;
        const int planes = int(xe) + int(ye) + int(ze);
        if (j == ny - 1) g.sets[0].second.push_back(p);
        if (xe && ze) g.sets[1].second.push_back(p);
        if (planes >= 2) g.sets[2].second.push_back(p);
      }
  pin(spec, g);

  // Springs, face by face; a face is a 2-D grid over its two free axes.
  SpringCollector c(g.x, spec);
  for (int f = 0; f < 6; ++f) {
    if (!face[f]) continue;
    const int axis = f / 2, fixed = (f % 2 == 0) ? 0 : N[axis] - 1;
    const int ua = axis == 0 ? 1 : 0, va = axis == 2 ? 1 : 2;
    weave(c, N[ua], N[va], [&](int u, int v) {
      int idx[3];
      idx[axis] = fixed;
      idx[ua] = u;
      idx[va] = v;
      return at(idx[0], idx[1], idx[2]);
    });
  }
  g.springs = c.take();
  g.cells = c.take_cells();

  if (spec.frame_radius_m > 0.0) add_box_frame(spec, at, g);
  return g;
}

NetGeometry build_flat(const NetSpec& spec) {
  const int nx = spec.points[0], nz = spec.points[2];
  NetGeometry g;
  g.x.resize(3, nx * nz);
  auto id = [&](int u, int v) { return u * nz + v; };
  for (int u = 0; u < nx; ++u)
    for (int v = 0; v < nz; ++v)
      g.x.col(id(u, v)) = spec.origin_m + Eigen::Vector3d((double(u) / (nx - 1) - 0.5) * spec.size_m.x(), 0.0,
                                                          (double(v) / (nz - 1) - 0.5) * spec.size_m.z());
  finish_masses(spec, g);
  // Sets: the edges and corners a knot lies on.
  for (const std::string& name : pin_names(NetShape::kFlat)) g.sets.emplace_back(name, std::vector<std::int32_t>{});
  for (int u = 0; u < nx; ++u)
    for (int v = 0; v < nz; ++v) {
      const bool u0 = u == 0, u1 = u == nx - 1, v0 = v == 0, v1 = v == nz - 1;
      const bool in[10] = {
          (u0 || u1) && (v0 || v1), u0 || u1 || v0 || v1, u0, u1, v0, v1, u0 && v0, u0 && v1, u1 && v0, u1 && v1};
      for (int k = 0; k < 10; ++k)
        if (in[k]) g.sets[static_cast<std::size_t>(k)].second.push_back(id(u, v));
    }
  pin(spec, g);
  SpringCollector c(g.x, spec);
  weave(c, nx, nz, id);
  g.springs = c.take();
  g.cells = c.take_cells();

  // Frame: a bar along each fully pinned edge.
  if (spec.frame_radius_m > 0.0) {
    auto edge = [&](int u0, int v0, int du, int dv, int n, const char* name) {
      if (!framed(spec, name)) return;
      for (int t = 0; t < n; ++t)
        if (!g.pinned[static_cast<std::size_t>(id(u0 + t * du, v0 + t * dv))]) return;
      g.capsules.push_back(
          {g.x.col(id(u0, v0)), g.x.col(id(u0 + (n - 1) * du, v0 + (n - 1) * dv)), spec.frame_radius_m});
    };
    edge(0, 0, 0, 1, nz, "x-");
    edge(nx - 1, 0, 0, 1, nz, "x+");
    edge(0, 0, 1, 0, nx, "z-");
    edge(0, nz - 1, 1, 0, nx, "z+");
    if (spec.frame_legs) add_legs(g.capsules, spec.legs_to_y_m);
  }
  return g;
}

// A net woven from faces (cylinder, disc, mesh): springs by weave_mesh's
// rule, pins from the shape's sets and the selectors, and the frame a
// capsule along each open edge whose two knots are pinned (a hoop's rim).
NetGeometry build_woven(const NetSpec& spec) {
  NetGeometry g;
  NetMesh built;
  if (spec.shape == NetShape::kCylinder) built = cylinder_mesh(spec, g.sets);
  if (spec.shape == NetShape::kDisc) built = disc_mesh(spec, g.sets);
  const NetMesh& mesh = spec.shape == NetShape::kMesh ? spec.mesh : built;
  std::array<bool, kSpringKinds> enabled{};
  for (int k = 0; k < kSpringKinds; ++k) enabled[k] = spec.springs[k].enabled;
  WovenMesh w = weave_mesh(mesh, spec.flaps, enabled);
  g.x = mesh.x;
  finish_masses(spec, g);
  add_loop_sets(g.x, w.loops, spec.shape == NetShape::kMesh, g.sets);
  pin(spec, g);
  g.springs = std::move(w.springs);
  for (int k = 0; k < kSpringKinds; ++k) {
    g.springs[k].stiffness_n_m = spec.springs[k].stiffness_n_m;
    g.springs[k].damper_n_s_m = spec.springs[k].damper_n_s_m;
  }
  g.cells = std::move(w.cells);
  g.flaps = w.flaps;
  g.grid_bends = w.grid_bends;
  // A knot may have a bar along its loop when the frame has no list, or
  // it is in a set the list names.
  std::vector<std::uint8_t> may(static_cast<std::size_t>(g.x.cols()), spec.frame_edges.empty() ? 1 : 0);
  for (const auto& [name, knots] : g.sets)
    if (contains(spec.frame_edges, name.c_str()))
      for (std::int32_t k : knots) may[static_cast<std::size_t>(k)] = 1;
  auto bar = [&](std::int32_t k) { return g.pinned[static_cast<std::size_t>(k)] && may[static_cast<std::size_t>(k)]; };
  if (spec.frame_radius_m > 0.0)
    for (const auto& loop : w.loops)
      for (std::size_t k = 0; k < loop.size(); ++k) {
        const std::int32_t a = loop[k], b = loop[(k + 1) % loop.size()];
        if (loop.size() > 1 && bar(a) && bar(b)) g.capsules.push_back({g.x.col(a), g.x.col(b), spec.frame_radius_m});
      }
  return g;
}

}  // namespace

std::vector<std::string> frame_edge_names(const NetSpec& spec) {
  if (spec.shape == NetShape::kBox) {
    std::vector<std::string> names;
    for (int axis = 0; axis < 3; ++axis)
      for (int ea = 0; ea < 2; ++ea)
        for (int eb = 0; eb < 2; ++eb) names.push_back(box_edge_name(axis, ea, eb));
    std::sort(names.begin(), names.end());
    return names;
  }
  if (spec.shape == NetShape::kFlat) return {"x-", "x+", "z-", "z+"};
  return pin_names(spec.shape);
}

const std::vector<std::string>& face_names() {
  static const std::vector<std::string> names{"x-", "x+", "y-", "y+", "z-", "z+"};
  return names;
}

const char* net_shape_name(NetShape shape) {
  switch (shape) {
    case NetShape::kBox:
      return "box";
    case NetShape::kFlat:
      return "flat";
    case NetShape::kCylinder:
      return "cylinder";
    case NetShape::kDisc:
      return "disc";
    case NetShape::kMesh:
      return "mesh";
  }
  return "?";
}

const std::vector<std::string>& pin_names(NetShape shape) {
  static const std::vector<std::string> box{"top_rim", "vertical_edges", "edges"};
  static const std::vector<std::string> flat{"corners", "border",      "edge_x-",     "edge_x+",     "edge_z-",
                                             "edge_z+", "corner_x-z-", "corner_x-z+", "corner_x+z-", "corner_x+z+"};
  static const std::vector<std::string> cylinder{"top", "bottom", "border"};
  static const std::vector<std::string> disc{"centre", "border"};
  static const std::vector<std::string> mesh{"border", "top_loop", "bottom_loop"};
  switch (shape) {
    case NetShape::kBox:
      return box;
    case NetShape::kFlat:
      return flat;
    case NetShape::kCylinder:
      return cylinder;
    case NetShape::kDisc:
      return disc;
    case NetShape::kMesh:
      break;
  }
  return mesh;
}

NetCounts count_net(const NetSpec& spec) {
  NetCounts c;
  const std::int64_t nx = spec.points[0], ny = spec.points[1], nz = spec.points[2];
  // Springs and cells of one face, a grid of nu x nv points (an upper bound:
  // faces share their edges).
  auto face = [&](std::int64_t nu, std::int64_t nv) {
    const std::int64_t per_kind[kSpringKinds] = {
        (nu - 1) * nv + nu * (nv - 1), 2 * (nu - 1) * (nv - 1),
        std::max<std::int64_t>(0, nu - 2) * nv + nu * std::max<std::int64_t>(0, nv - 2)};
    for (int k = 0; k < kSpringKinds; ++k)
      if (spec.springs[static_cast<std::size_t>(k)].enabled) c.springs += per_kind[k];
    c.cells += 2 * (nu - 1) * (nv - 1);
  };
  if (spec.shape == NetShape::kFlat) {
    c.knots = nx * nz;
    face(nx, nz);
    return c;
  }
  if (spec.shape == NetShape::kMesh) {
    // A mesh's edges, diagonals, flaps and bends: at most 3 of each per
    // face corner; two cells per quad.
    c.knots = spec.mesh.x.cols();
    const auto faces = static_cast<std::int64_t>(spec.mesh.faces.size());
    c.springs = 12 * faces;
    c.cells = 2 * faces;
    return c;
  }
  if (spec.shape == NetShape::kCylinder || spec.shape == NetShape::kDisc) {
    // As a grid wrapped round, knots at most its points (a cylinder's
    // closing rings as many as its bottom radius holds at its rings'
    // spacing, or fewer).
    std::int64_t around = nx, rings = ny;
    if (spec.shape == NetShape::kCylinder && spec.closed_bottom) {
      const double spacing = spec.length_m / static_cast<double>(std::max<std::int64_t>(1, ny - 1));
      rings += static_cast<std::int64_t>(std::min(1e9, spec.bottom_radius_m / std::max(spacing, 1e-9))) + 1;
    }
    if (spec.shape == NetShape::kDisc && spec.disc_layout == DiscLayout::kRings) std::swap(around, rings);
    if (spec.shape == NetShape::kDisc && spec.disc_layout == DiscLayout::kGrid) around = rings = nx;
    c.knots = around * rings + 1;
    face(around + 1, rings + 1);
    return c;
  }
  const std::array<bool, 6> f = present_faces(spec);
  const std::int64_t n[3] = {nx, ny, nz};
  std::int64_t all = 1, inside = 1;
  for (int a = 0; a < 3; ++a) {
    all *= n[a];
    inside *= n[a] - int(f[2 * a]) - int(f[2 * a + 1]);
  }
  c.knots = all - inside;
  c.index_rows = nx * ny;
  for (int a = 0; a < 3; ++a)
    if (f[2 * a] || f[2 * a + 1]) {
      const std::int64_t nu = n[a == 0 ? 1 : 0], nv = n[a == 2 ? 1 : 2];
      for (int side = 0; side < 2; ++side)
        if (f[2 * a + side]) face(nu, nv);
    }
  return c;
}

NetGeometry build_net(const NetSpec& spec) {
  check_spec(spec);
  if (spec.shape == NetShape::kBox) return build_box(spec);
  if (spec.shape == NetShape::kFlat) return build_flat(spec);
  NetGeometry g = build_woven(spec);
  for (const std::string& p : spec.pins)
    if (std::none_of(g.sets.begin(), g.sets.end(), [&](const auto& s) { return s.first == p; }))
      throw std::invalid_argument(
          "pins: this mesh has no \"" + p + "\" (its open edges make " +
          std::to_string(
              std::count_if(g.sets.begin(), g.sets.end(), [](const auto& s) { return s.first.starts_with("loop_"); })) +
          " loops, loop_0 up)");
  return g;
}

}  // namespace swish
