#include "scene/net_reader.hpp"

#include <Eigen/Geometry>
#include <numbers>
#include <sstream>

#include "engine/limits.hpp"
#include "engine/net_builder.hpp"
#include "scene/net_mesh_file.hpp"
#include "scene/scene_keys.hpp"

namespace swish {

namespace {

void read_springs(TableReader& net, const char* kind, SpringParams& p) {
  auto t = net.table(kind);
  if (!t) return;
  p.enabled = t->boolean("enabled");
  p.stiffness_n_m = t->number("stiffness_n_m");
  p.damper_n_s_m = t->number("damper_n_s_m");
  t->finish();
}

NetShape shape_named(const std::string& name) {
  for (NetShape s : {NetShape::kBox, NetShape::kFlat, NetShape::kCylinder, NetShape::kDisc, NetShape::kMesh})
    if (name == net_shape_name(s)) return s;
  return NetShape::kBox;
}

// Whole numbers from `points` (n of them, `def` when absent: empty means
// required), each at least `least`.
std::vector<int> read_points(TableReader& t, const std::vector<double>& def, std::size_t n, int least,
                             const char* what) {
  if (def.empty() && !t.has("points")) t.fail("points", std::string("this net needs points = ") + what);
  const std::vector<double> pts = t.numbers("points", def, n);
  std::vector<int> out;
  for (double p : pts) {
    if (p != static_cast<int>(p)) t.fail("points", std::string("points ") + what + " must be integers");
    if (p < least)
      t.fail("points", std::string("points ") + what + " must be at least " + std::to_string(least) + ", got " +
                           std::to_string(static_cast<int>(p)));
    out.push_back(static_cast<int>(p));
  }
  return out;
}

// A box or a flat net: where, how large, how many knots, which faces.
void read_grid_shape(TableReader& t, NetSpec& n) {
  const bool box = n.shape == NetShape::kBox;
  const std::size_t dims = box ? 3 : 2;
  const char* dims_note = box ? "[nx, ny, nz]" : "[nx, nz]";
  if (!box) {
    n.faces.clear();
    n.pins = {"corners"};
  }
  const std::vector<double> size = box ? t.numbers("size_m", {n.size_m.x(), n.size_m.y(), n.size_m.z()}, 3)
                                       : t.numbers("size_m", {n.size_m.x(), n.size_m.z()}, 2);
  n.size_m = box ? Eigen::Vector3d(size[0], size[1], size[2]) : Eigen::Vector3d(size[0], 0.0, size[1]);
  const std::vector<double> def =
      box ? std::vector<double>{double(n.points[0]), double(n.points[1]), double(n.points[2])} : std::vector<double>{};
  const std::vector<int> pts = read_points(t, def, dims, 2, dims_note);
  n.points = box ? std::array<int, 3>{pts[0], pts[1], pts[2]} : std::array<int, 3>{pts[0], 1, pts[1]};
  if (box) {
    n.faces = t.strings("faces");
    if (n.faces.empty()) t.error("faces", "a box net needs at least one face");
  }
}

// A cylinder (tube, frustum, cone) or a disc.
void read_round_shape(TableReader& t, NetSpec& n) {
  n.faces.clear();
  n.radius_m = t.number("radius_m");
  if (n.shape == NetShape::kCylinder) {
    n.pins = {"top"};
    n.bottom_radius_m = t.number("bottom_radius_m", n.radius_m);
    n.length_m = t.number("length_m");
    n.closed_bottom = t.boolean("closed_bottom");
    if (n.closed_bottom && n.bottom_radius_m == 0.0)
      t.error("closed_bottom", "a cone (bottom_radius_m = 0) is closed already");
    const std::vector<int> pts = read_points(t, {12, 5}, 2, 2, "[around, rings]");
    if (pts[0] < 3) t.fail("points", "a cylinder needs at least 3 knots around, got " + std::to_string(pts[0]));
    n.points = {pts[0], pts[1], 0};
    return;
  }
  n.pins = {"border"};
  n.disc_layout = t.choice("layout") == "grid" ? DiscLayout::kGrid : DiscLayout::kRings;
  if (n.disc_layout == DiscLayout::kGrid) {
    n.points = {read_points(t, {15}, 1, 3, "[n] (across the disc)")[0], 0, 0};
  } else {
    const std::vector<int> pts = read_points(t, {6, 24}, 2, 2, "[rings, spokes]");
    if (pts[1] < 3) t.fail("points", "a disc needs at least 3 spokes, got " + std::to_string(pts[1]));
    n.points = {pts[0], pts[1], 0};
  }
}

// A mesh file, read, placed (scaled, turned about x, y, z, moved) and welded.
void read_mesh_shape(TableReader& t, NetSpec& n, const std::string& folder) {
  n.faces.clear();
  n.pins = {"top_loop"};
  if (!t.has("mesh")) t.fail("mesh", "a mesh net needs net.mesh = \"FILE\"");
  const std::string rel = t.text("mesh", "");
  const std::string path = rel.empty() || rel[0] == '/' ? rel : folder + rel;
  const double scale = t.number("mesh_scale");
  const Eigen::Vector3d turn = t.vec3("mesh_rotation_deg") * (std::numbers::pi / 180.0);
  const Eigen::Vector3d move = t.vec3("mesh_translation_m");
  const double weld = t.number("weld_m");
  n.flaps = t.choice("triangle_springs") == "bending" ? FlapKind::kBending : FlapKind::kShear;
  NetMesh raw;
  try {
    raw = read_net_mesh(path, memory_budget_bytes());
  } catch (const std::runtime_error& e) {
    t.fail("mesh", path + ": " + e.what());
  }
  const Eigen::Matrix3d r =
      (Eigen::AngleAxisd(turn.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(turn.y(), Eigen::Vector3d::UnitY()) *
       Eigen::AngleAxisd(turn.x(), Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  const bool turned = turn != Eigen::Vector3d::Zero();
  for (Eigen::Index k = 0; k < raw.x.cols(); ++k) {
    Eigen::Vector3d p = raw.x.col(k) * scale;
    if (turned) p = r * p;  // an unturned mesh's knots stay exactly where the file has them
    raw.x.col(k) = p + move;
  }
  std::size_t dropped = 0;
  try {
    n.mesh = weld_mesh(raw, weld, &dropped);
  } catch (const std::invalid_argument& e) {
    t.fail("mesh", path + ": " + e.what());
  }
  n.mesh_file = path;
  if (n.mesh.x.cols() > 0) n.origin_m = 0.5 * (n.mesh.x.rowwise().minCoeff() + n.mesh.x.rowwise().maxCoeff());
}

// Pins beyond the named sets: by index, inside boxes, nearest to points.
// Each selector's key, for what the build says it took.
std::vector<std::string> read_selectors(TableReader& t, NetSpec& n) {
  std::vector<std::string> where;
  if (t.has("pin_knots")) {
    PinSelector s;
    for (double k : t.numbers("pin_knots", {}, 0)) {
      if (k != static_cast<std::int32_t>(k)) t.fail("pin_knots", "knot indices must be integers");
      s.knots.push_back(static_cast<std::int32_t>(k));
    }
    n.selectors.push_back(std::move(s));
    where.push_back("pin_knots");
  }
  std::size_t b = 0;
  for (TableReader& box : t.tables("pin_boxes")) {
    PinSelector s;
    s.kind = PinSelector::Kind::kBox;
    if (!box.has("min_m") || !box.has("max_m"))
      box.fail(box.has("min_m") ? "max_m" : "min_m", "a pin box needs min_m and max_m");
    s.lo = box.vec3("min_m", Eigen::Vector3d::Zero());
    s.hi = box.vec3("max_m", Eigen::Vector3d::Zero());
    box.finish();
    if ((s.lo.array() > s.hi.array()).any())
      box.error("max_m", "the box's max_m must be at least its min_m on each axis");
    n.selectors.push_back(s);
    where.push_back("pin_boxes[" + std::to_string(b++) + "]");
  }
  std::size_t p = 0;
  for (TableReader& near : t.tables("pin_nearest")) {
    PinSelector s;
    s.kind = PinSelector::Kind::kNearest;
    if (!near.has("point_m")) near.fail("point_m", "a pin_nearest entry needs point_m");
    s.point = near.vec3("point_m", Eigen::Vector3d::Zero());
    s.count = near.integer("count");
    near.finish();
    n.selectors.push_back(s);
    where.push_back("pin_nearest[" + std::to_string(p++) + "]");
  }
  return where;
}

// The net's shape and its pins.
std::vector<std::string> read_net_shape(TableReader& t, NetSpec& n, const std::string& folder) {
  n.shape = shape_named(t.choice("shape"));
  if (n.shape != NetShape::kMesh) n.origin_m = t.vec3("origin_m");
  if (n.shape == NetShape::kBox || n.shape == NetShape::kFlat) read_grid_shape(t, n);
  if (n.shape == NetShape::kCylinder || n.shape == NetShape::kDisc) read_round_shape(t, n);
  if (n.shape == NetShape::kMesh) read_mesh_shape(t, n, folder);
  // Other shapes' keys: checked, then ignored (with a warning).
  for (const SceneKey& k : scene_keys())
    if (k.section() == "net" && !used_by(k.nets, n.shape)) t.check(k.name());
  // A mesh's loops are known once it is built: its names are checked there.
  n.pins = n.shape == NetShape::kMesh ? t.strings("pins", n.pins, {}) : t.strings("pins", n.pins, pin_names(n.shape));
  return read_selectors(t, n);
}

// Extra springs between two knots: [[net.ties]] knots = [a, b], rest_m
// (default: their distance at the start), kind (whose coefficients).
struct Tie {
  TableReader where;
  std::int32_t a, b;
  double rest_m;
  int kind;
};

std::vector<Tie> read_ties(TableReader& t) {
  std::vector<Tie> ties;
  // Each tie on its own: a mistake in one leaves it out and the next is read.
  for (TableReader& tie : t.tables("ties"))
    tie.context().collect([&] {
      const std::vector<double> knots = tie.numbers("knots", {}, 2);
      for (double k : knots)
        if (k != static_cast<std::int32_t>(k)) tie.fail("knots", "knot indices must be integers");
      const double rest = tie.number("rest_m", -1.0);
      const std::string kind = tie.choice("kind");
      const int kind_index = kind == "structural" ? 0 : kind == "shear" ? 1 : 2;
      tie.finish();
      if (knots[0] == knots[1]) tie.fail("knots", "a tie joins two different knots");
      ties.push_back({tie, static_cast<std::int32_t>(knots[0]), static_cast<std::int32_t>(knots[1]),
                      tie.has("rest_m") ? rest : -1.0, kind_index});
    });
  return ties;
}

// The net built, once its size is known to fit the memory budget, with its
// ties added.
NetGeometry build_checked(TableReader& t, const NetSpec& n, std::vector<Tie>& ties) {
  // The net's size, from its counts, before a byte of it is allocated.
  const NetCounts counts = count_net(n);
  const double need = net_memory_bytes(counts);
  if (need > static_cast<double>(memory_budget_bytes()))
    t.fail(n.shape == NetShape::kMesh ? "mesh" : "points",
           "a net of " + std::to_string(counts.knots) + " knots and up to " + std::to_string(counts.springs) +
               " springs needs about " + bytes_text(need) + " of memory, beyond the memory budget of " +
               bytes_text(static_cast<double>(memory_budget_bytes())) +
               " (set with --memory-budget or SWISH_MEMORY_BUDGET)");
  NetGeometry g;
  try {
    g = build_net(n);
  } catch (const std::invalid_argument& e) {
    // "pins: ...": said at the key it names, where the scene gives it.
    const std::string what = e.what();
    const std::string key = what.substr(0, what.find(':'));
    if (key.size() < what.size() && t.has(key)) throw SceneError(t.location(key) + "net." + what);
    // A mesh's faults are its file's, said at the key that names it.
    if (n.shape == NetShape::kMesh && t.has("mesh"))
      throw SceneError(t.location("mesh") + "net.mesh: " + n.mesh_file + ": " + what);
    throw SceneError(t.where_table() + "net: " + what);
  }
  for (Tie& tie : ties) {
    const auto n_knots = static_cast<std::int32_t>(g.x.cols());
    if (tie.a >= n_knots || tie.b >= n_knots) {
      tie.where.error("knots", "the net has knots 0 to " + std::to_string(n_knots - 1));
      continue;
    }
    SpringSet& set = g.springs[static_cast<std::size_t>(tie.kind)];
    if (!n.springs[static_cast<std::size_t>(tie.kind)].enabled) {
      tie.where.error("kind", "that kind of spring is not enabled in this net");
      continue;
    }
    set.i.push_back(tie.a);
    set.j.push_back(tie.b);
    set.rest_m.push_back(tie.rest_m >= 0.0 ? tie.rest_m : (g.x.col(tie.a) - g.x.col(tie.b)).norm());
  }
  return g;
}

// What each pin selector took: none is a mistake, said at the selector.
void check_selectors(TableReader& t, const NetGeometry& g, const NetSpec& n, const std::vector<std::string>& keys,
                     Scene& scene) {
  scene.pin_counts.clear();
  for (const std::string& p : n.pins)
    for (const auto& [name, knots] : g.sets)
      if (name == p) scene.pin_counts.emplace_back("\"" + p + "\"", knots.size());
  const auto knots = static_cast<std::int64_t>(g.x.cols());
  std::vector<TableReader> boxes = t.tables("pin_boxes"), nearest = t.tables("pin_nearest");
  for (std::size_t s = 0; s < n.selectors.size(); ++s) {
    const PinSelector& sel = n.selectors[s];
    scene.pin_counts.emplace_back(keys[s], g.selected[s]);
    if (sel.kind == PinSelector::Kind::kKnots) {
      for (std::int32_t k : sel.knots)
        if (k >= knots)
          t.error("pin_knots", "knot " + std::to_string(k) + ": the net has knots 0 to " + std::to_string(knots - 1));
      continue;
    }
    if (g.selected[s] > 0 || sel.kind != PinSelector::Kind::kBox) continue;
    const Eigen::Vector3d lo = g.x.rowwise().minCoeff(), hi = g.x.rowwise().maxCoeff();
    auto num = [](double v) {
      std::ostringstream o;
      o << v;
      return o.str();
    };
    const std::string span = "the net's knots lie in x " + num(lo.x()) + " to " + num(hi.x()) + ", y " + num(lo.y()) +
                             " to " + num(hi.y()) + ", z " + num(lo.z()) + " to " + num(hi.z()) + " m";
    const std::size_t index = std::stoul(keys[s].substr(keys[s].find('[') + 1));
    boxes[index].error("min_m", "net." + keys[s] + " selects no knots (" + span + ")");
  }
}

}  // namespace

void read_net(TableReader& root, Scene& scene, const std::string& folder) {
  NetSpec& n = scene.net;
  const std::size_t mistakes_before = root.context().error_count();
  auto t = root.table("net");
  if (!t) root.fail("net", "a scene needs a [net] table");
  // A shape that cannot be read is the net's one mistake: the rest of [net]
  // and [frame] follows from it, and is not read (nor said to be unknown).
  std::vector<std::string> selector_keys;
  bool shaped = false;
  root.context().collect([&] {
    selector_keys = read_net_shape(*t, n, folder);
    shaped = true;
  });
  if (!shaped) {
    root.table("frame");
    return;
  }
  scene.located["net.origin_m"] = t->has("origin_m") ? t->location("origin_m") : t->where_table();
  n.particle_mass_kg = t->number("particle_mass_kg");
  n.total_mass_kg = t->number("total_mass_kg", 0.0);
  if (t->has("particle_mass_kg") && t->has("total_mass_kg"))
    t->error("total_mass_kg", "give particle_mass_kg or total_mass_kg, not both");
  const bool cells = t->boolean("cells_collide");
  scene.model.max_stretch = t->number("max_stretch");
  scene.model.net_rolling_resistance = t->number("rolling_resistance");
  read_springs(*t, "structural", n.springs[0]);
  read_springs(*t, "shear", n.springs[1]);
  read_springs(*t, "bending", n.springs[2]);
  std::vector<Tie> ties = read_ties(*t);
  t->finish();

  if (auto f = root.table("frame")) {
    n.frame_radius_m = f->number("radius_m");
    n.frame_leg_extension_m = f->number("leg_extension_m");
    n.frame_legs = f->boolean("legs");
    // A mesh's loops are known once built: any name is taken (one that
    // names no set frames nothing).
    n.frame_edges =
        f->strings("edges", {}, n.shape == NetShape::kMesh ? std::vector<std::string>{} : frame_edge_names(n));
    f->finish();
  }
  n.legs_to_y_m = scene.model.ground_y_m;
  // A net read with mistakes is not built: what its build would say
  // follows from them.
  if (root.context().error_count() != mistakes_before) return;

  NetGeometry g = build_checked(*t, n, ties);
  check_selectors(*t, g, n, selector_keys, scene);
  scene.weave_rule.clear();
  if (n.shape == NetShape::kMesh) {
    const std::size_t quads = n.mesh.quads(), triangles = n.mesh.faces.size() - quads;
    scene.weave_rule = std::to_string(quads) + " quads (shear across both diagonals, " + std::to_string(g.grid_bends) +
                       " bending springs along grid lines), " + std::to_string(triangles) + " triangles (" +
                       std::to_string(g.flaps) + " springs across shared edges, as " +
                       (n.flaps == FlapKind::kShear ? "shear" : "bending") + ")";
  }
  Model& m = scene.model;
  m.rest_position_m = std::move(g.x);
  m.mass_kg = std::move(g.mass_kg);
  m.pinned = std::move(g.pinned);
  m.springs = std::move(g.springs);
  m.capsules = std::move(g.capsules);
  m.surface = std::move(g.cells);
  if (cells) m.cells = m.surface;
  m.finalize();
}

}  // namespace swish
