#include "scene/scene_loader.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <fstream>
#include <optional>
#include <sstream>

#include "engine/effects/cell_wind.hpp"
#include "engine/effects/magnus.hpp"
#include "engine/limits.hpp"
#include "engine/thrower.hpp"
#include "scene/camera_fit.hpp"
#include "scene/data_dir.hpp"
#include "scene/overrides.hpp"
#include "scene/scene_keys.hpp"
#include "scene/table_reader.hpp"
#include "scene/toml_guard.hpp"

namespace swish {

namespace {

std::vector<std::string> names_of(auto name_fn, int count) {
  std::vector<std::string> out;
  for (int i = 0; i < count; ++i) out.emplace_back(name_fn(i));
  return out;
}

void read_simulation(TableReader& root, Scene& scene) {
  Model& m = scene.model;
  auto t = root.table("simulation");
  if (!t) return;
  const auto names = names_of([](int i) { return integrator_name(static_cast<Integrator>(i)); }, kIntegratorCount);
  const std::string integ = t->choice("integrator");
  m.integrator = static_cast<Integrator>(std::find(names.begin(), names.end(), integ) - names.begin());
  m.dt_s = t->number("dt_s");
  for (const char* key : {"dt_s", "duration_s"})
    if (t->has(key)) scene.located[std::string("simulation.") + key] = t->location(key);
  if (m.dt_s > 1.0) t->fail("dt_s", "a step of more than 1 s is not a time step");
  scene.duration_s = t->number("duration_s");
  m.cg_tolerance = t->number("cg_tolerance");
  m.cg_max_iterations = t->integer("cg_max_iterations");
  m.lg_iterations = t->integer("iterations");
  m.lg_chebyshev = t->boolean("chebyshev");
  t->finish();
}

// [effects]: what the scene names; an effect it does not name takes its
// default (scene_keys.hpp), which for the ball contacts depends on the balls.
using NamedEffects = std::array<std::optional<bool>, kEffectCount>;

NamedEffects read_effects(TableReader& root, const ReadContext& ctx, Scene& scene) {
  NamedEffects named;
  if (auto t = root.table("effects")) {
    for (int e = 0; e < kEffectCount; ++e) {
      const std::string name = effect_name(static_cast<Effect>(e));
      if (!t->has(name)) continue;
      named[e] = t->boolean(name);
      scene.effect_why[e] = ctx.override_of("effects." + name) ? "--set" : "the scene";
    }
    t->finish();
  }
  return named;
}

// The effects on, from what the scene names and the defaults for its balls
// and frame.
void set_effects(const NamedEffects& named, Scene& scene, std::size_t balls, bool frame) {
  std::vector<Effect> on;
  for (int e = 0; e < kEffectCount; ++e) {
    std::string why;
    const bool def = effect_default(static_cast<Effect>(e), balls, frame, &why);
    if (!named[e]) scene.effect_why[e] = why;
    if (named[e].value_or(def)) on.push_back(static_cast<Effect>(e));
  }
  scene.model.set_effects(on);
}

void read_world(TableReader& root, Model& m) {
  auto t = root.table("world");
  if (!t) return;
  m.gravity_m_s2 = t->vec3("gravity_m_s2");
  m.ground_y_m = t->number("ground_y_m");
  m.epsilon_m = t->number("epsilon_m");
  m.restitution = t->number("restitution");
  m.friction = t->number("friction");
  m.rest_speed_m_s = t->number("rest_speed_m_s");
  m.air_drag_n_s_m = t->number("air_drag_n_s_m");
  m.wind_m_s = t->vec3("wind_m_s");
  m.wind_drag_n_s_m = t->number("wind_drag_n_s_m");
  m.ground_rolling_resistance = t->number("rolling_resistance");
  t->finish();
}

// [magnus]: the Magnus lift's coefficient (engine/effects/magnus.hpp).
void read_magnus(TableReader& root, Model& m) {
  auto t = root.table("magnus");
  if (!t) return;
  MagnusLift* lift = find_effect<MagnusLift>(m);
  const double s = t->number("coefficient_kg");
  if (lift) lift->coefficient_kg = s;
  t->finish();
}

// [cell_wind]: the cells' wind pressure coefficient (engine/effects/cell_wind.hpp).
void read_cell_wind(TableReader& root, Model& m) {
  auto t = root.table("cell_wind");
  if (!t) return;
  CellWind* wind = find_effect<CellWind>(m);
  const double c = t->number("drag_n_s_m3");
  if (wind) wind->drag_n_s_m3 = c;
  t->finish();
}

void read_springs(TableReader& net, const char* kind, SpringParams& p) {
  auto t = net.table(kind);
  if (!t) return;
  p.enabled = t->boolean("enabled");
  p.stiffness_n_m = t->number("stiffness_n_m");
  p.damper_n_s_m = t->number("damper_n_s_m");
  t->finish();
}

// The net's shape: box or flat, where, how large, how many knots, which
// faces and pins.
void read_net_shape(TableReader& t, NetSpec& n) {
  const std::string shape = t.choice("shape");
  n.shape = shape == "box" ? NetShape::kBox : NetShape::kFlat;
  const std::size_t dims = n.shape == NetShape::kBox ? 3 : 2;
  const char* dims_note = n.shape == NetShape::kBox ? "(x, y, z)" : "(x, z)";
  n.origin_m = t.vec3("origin_m");
  if (n.shape == NetShape::kFlat) {
    n.faces.clear();
    n.pins = {"corners"};
  }
  const std::vector<double> size = dims == 3 ? t.numbers("size_m", {n.size_m.x(), n.size_m.y(), n.size_m.z()}, 3)
                                             : t.numbers("size_m", {n.size_m.x(), n.size_m.z()}, 2);
  if (dims == 3)
    n.size_m = {size[0], size[1], size[2]};
  else
    n.size_m = {size[0], 0.0, size[1]};
  if (t.has("points")) {
    const std::vector<double> pts = t.numbers("points", {}, dims);
    for (double p : pts)
      if (p != static_cast<int>(p)) t.fail("points", std::string("grid points ") + dims_note + " must be integers");
    if (dims == 3)
      n.points = {int(pts[0]), int(pts[1]), int(pts[2])};
    else
      n.points = {int(pts[0]), 1, int(pts[1])};
  } else if (dims == 2) {
    t.fail("points", "a flat net needs points = [nx, nz]");
  }
  if (n.shape == NetShape::kBox) {
    n.faces = t.strings("faces");
    if (n.faces.empty()) t.fail("faces", "a box net needs at least one face");
  } else if (t.has("faces")) {
    t.strings("faces", {}, face_names());  // checked, and then ignored with a warning
  }
  n.pins = t.strings("pins", n.pins, pin_names(n.shape));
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
  for (TableReader& tie : t.tables("ties")) {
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
  }
  return ties;
}

// The net built, once its size is known to fit the memory budget, with its
// ties added.
NetGeometry build_checked(TableReader& t, const NetSpec& n, std::vector<Tie>& ties) {
  // The net's size, from its counts, before a byte of it is allocated.
  const NetCounts counts = count_net(n);
  const double need = net_memory_bytes(counts);
  if (need > static_cast<double>(memory_budget_bytes()))
    t.fail("points", "a net of " + std::to_string(counts.knots) + " knots and up to " + std::to_string(counts.springs) +
                         " springs needs about " + bytes_text(need) + " of memory, beyond the memory budget of " +
                         bytes_text(static_cast<double>(memory_budget_bytes())) +
                         " (set with --memory-budget or SWISH_MEMORY_BUDGET)");
  NetGeometry g;
  try {
    g = build_net(n);
  } catch (const std::invalid_argument& e) {
    throw SceneError(t.where_table() + "net: " + e.what());
  }
  for (Tie& tie : ties) {
    const auto n_knots = static_cast<std::int32_t>(g.x.cols());
    if (tie.a >= n_knots || tie.b >= n_knots)
      tie.where.fail("knots", "the net has knots 0 to " + std::to_string(n_knots - 1));
    SpringSet& set = g.springs[static_cast<std::size_t>(tie.kind)];
    if (!n.springs[static_cast<std::size_t>(tie.kind)].enabled)
      tie.where.fail("kind", "that kind of spring is not enabled in this net");
    set.i.push_back(tie.a);
    set.j.push_back(tie.b);
    set.rest_m.push_back(tie.rest_m >= 0.0 ? tie.rest_m : (g.x.col(tie.a) - g.x.col(tie.b)).norm());
  }
  return g;
}

void read_net(TableReader& root, Scene& scene) {
  NetSpec& n = scene.net;
  auto t = root.table("net");
  if (!t) root.fail("net", "a scene needs a [net] table");
  read_net_shape(*t, n);
  n.particle_mass_kg = t->number("particle_mass_kg");
  n.total_mass_kg = t->number("total_mass_kg", 0.0);
  if (t->has("particle_mass_kg") && t->has("total_mass_kg"))
    t->fail("total_mass_kg", "give particle_mass_kg or total_mass_kg, not both");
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
    f->finish();
  }
  n.legs_to_y_m = scene.model.ground_y_m;

  NetGeometry g = build_checked(*t, n, ties);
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

struct BallDefaults {
  double radius_m = 0.3, mass_kg = 1.0;
};

BallDefaults read_balls(TableReader& root, Model& m) {
  BallDefaults d;
  if (auto t = root.table("balls")) {
    d.radius_m = t->number("radius_m");
    d.mass_kg = t->number("mass_kg");
    m.ball_restitution = t->number("restitution");
    m.ball_friction = t->number("friction");
    t->finish();
  }
  return d;
}

// Where an aimed throw goes: the centre of the net's top (the extent of its
// highest knots: a basket's rim, a flat net's whole surface), at their height.
Eigen::Vector3d opening_centre(const Model& m) {
  if (m.rest_position_m.cols() == 0) return Eigen::Vector3d::Zero();
  const double top = m.rest_position_m.row(1).maxCoeff();
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = Eigen::Vector3d::Constant(-1e300);
  for (Eigen::Index p = 0; p < m.rest_position_m.cols(); ++p)
    if (m.rest_position_m(1, p) >= top - 1e-9) {
      lo = lo.cwiseMin(m.rest_position_m.col(p));
      hi = hi.cwiseMax(m.rest_position_m.col(p));
    }
  return 0.5 * (lo + hi);
}

void read_throws(TableReader& root, Scene& scene, const BallDefaults& d) {
  Model& m = scene.model;
  std::vector<Throw> throws;
  if (auto t = root.table("thrower")) {
    ThrowerSpec spec;
    spec.seed = static_cast<std::uint32_t>(t->integer("seed"));
    spec.count = t->integer("count");
    spec.first_s = t->number("first_s");
    spec.interval_s = t->number("interval_s");
    spec.aim_m = t->vec3("aim_m", scene.net.origin_m);
    spec.radius_m = d.radius_m;
    spec.mass_kg = d.mass_kg;
    spec.rule = t->choice("rule") == "aimed" ? ThrowRule::kAimed : ThrowRule::kReference;
    spec.apex_above_target_m = t->number("apex_above_rim_m");
    spec.flight_s = t->number("flight_s", 0.0);
    if (spec.rule == ThrowRule::kReference)
      for (const char* key : {"apex_above_rim_m", "flight_s"})
        if (t->has(key)) t->fail(key, "only the aimed rule takes it (thrower.rule = \"aimed\")");
    if (t->has("apex_above_rim_m") && t->has("flight_s"))
      t->fail("flight_s", "give apex_above_rim_m or flight_s, not both");
    spec.target_m = opening_centre(m);
    spec.gravity_m_s2 = m.has(Effect::kGravity) ? m.gravity_m_s2 : Eigen::Vector3d::Zero();
    if (m.has(Effect::kAirDrag)) spec.drag_n_s_m += m.air_drag_n_s_m;
    if (m.has(Effect::kWind)) {
      spec.drag_n_s_m += m.wind_drag_n_s_m;
      spec.drag_force_n = m.wind_drag_n_s_m * m.wind_m_s;
    }
    t->finish();
    throws = seeded_throws(spec);
  }
  for (TableReader& t : root.tables("throws")) {
    Throw th;
    th.time_s = t.number("time_s");
    th.position_m = t.vec3("position_m", Eigen::Vector3d::Zero());
    if (!t.has("position_m")) t.fail("position_m", "a throw needs a position_m");
    th.velocity_m_s = t.vec3("velocity_m_s");
    th.spin_rad_s = t.vec3("spin_rad_s");
    th.radius_m = t.number("radius_m", d.radius_m);
    th.mass_kg = t.number("mass_kg", d.mass_kg);
    t.finish();
    throws.push_back(th);
  }
  std::stable_sort(throws.begin(), throws.end(), [](const Throw& a, const Throw& b) { return a.time_s < b.time_s; });
  m.throws = std::move(throws);
}

void read_view(TableReader& root, Scene& scene, const std::string& folder) {
  ViewSpec& v = scene.view;
  v.target_m = scene.net.origin_m;
  if (auto t = root.table("camera")) {
    v.fit_eye = !t->has("eye_m");
    v.fit_target = v.fit_eye && !t->has("target_m");
    v.eye_m = t->vec3("eye_m", v.eye_m);
    v.target_m = t->vec3("target_m", v.target_m);
    v.fov_deg = t->number("fov_deg");
    v.camera_view = t->choice("view");
    if (!v.fit_eye && t->has("view"))
      scene.warnings.push_back(t->location("view") + "camera.view does nothing when camera.eye_m is given");
    t->finish();
  }
  if (v.fit_eye) {
    v.framing = framing_points(scene.model, scene.duration_s);
    v = framed_view(v, 16.0 / 9.0);
  }
  // A path the scene gives is relative to the scene file; by default
  // swish's own assets/ folder is used, wherever the scene lives.
  const DataDir data = find_data_dir();
  auto asset = [&](std::optional<TableReader>& t, const char* key, const char* def) {
    if (!t || !t->has(key)) return AssetRef{data.path + "/assets/" + def, "", data.path + " (" + data.how + ")"};
    std::string rel = t->text(key, def);
    const std::string path = rel.empty() || rel[0] == '/' ? rel : folder + rel;
    return AssetRef{path, std::string("render.") + key, ""};
  };
  auto t = root.table("render");
  SceneAssets& a = scene.assets;
  a.ball_mesh = asset(t, "ball_mesh", "ball.obj");
  a.ball_texture = asset(t, "ball_texture", "ball.png");
  a.frame_mesh = asset(t, "frame_mesh", "cylinder.obj");
  a.ground_texture = asset(t, "ground_texture", "ground.png");
  if (!t) return;
  v.draw_springs[0] = t->boolean("draw_structural");
  v.draw_springs[1] = t->boolean("draw_shear");
  v.draw_springs[2] = t->boolean("draw_bending");
  v.draw_knots = t->boolean("draw_knots");
  v.string_radius_m = t->number("string_radius_m");
  v.knot_radius_m = t->number("knot_radius_m");
  v.string_color = t->vec3("string_color");
  v.knot_color = t->vec3("knot_color");
  v.frame_color = t->vec3("frame_color");
  v.ground_tile_m = t->number("ground_tile_m");
  t->finish();
}

void read_monitor(TableReader& root, Model& m) {
  auto t = root.table("monitor");
  if (!t) return;
  m.monitor.enabled = t->boolean("enabled");
  m.monitor.max_speed_m_s = t->number("max_speed_m_s");
  m.monitor.energy_growth_j = t->number("energy_growth_j");
  m.monitor.energy_growth_fraction = t->number("energy_growth_fraction");
  m.monitor.energy_every_steps = t->integer("energy_every_steps");
  t->finish();
}

// Warnings for keys the scene sets that do nothing for its net's shape.
void warn_shape_keys(const toml::table& doc, const ReadContext& ctx, Scene& scene) {
  const bool box = scene.net.shape == NetShape::kBox;
  for (const SceneKey& k : scene_keys()) {
    if (k.nets == NetUse::kAny || (k.nets == NetUse::kBox) == box) continue;
    const toml::node* n = doc.at_path(k.path).node();
    if (!n) continue;
    std::string loc = ctx.file + ": ";
    if (const std::string* o = ctx.override_of(k.path))
      loc = *o + ": ";
    else if (n->source().begin.line > 0)
      loc = ctx.file + ":" + std::to_string(n->source().begin.line) + ":" + std::to_string(n->source().begin.column) +
            ": ";
    scene.warnings.push_back(loc + k.path + " does nothing on a " + (box ? "box" : "flat") + " net (" +
                             (box ? "flat" : "box") + " nets only); ignored");
  }
}

Scene load(toml::table& doc, const std::string& name, const std::vector<std::string>& overrides) {
  const auto slash = name.find_last_of('/');
  const std::string folder = slash == std::string::npos ? std::string() : name.substr(0, slash + 1);
  ReadContext ctx;
  ctx.file = name;
  ctx.overridden = apply_overrides(doc, overrides);
  TableReader root(doc, "", ctx);
  Scene scene;
  scene.path = name;
  read_simulation(root, scene);
  const NamedEffects effects = read_effects(root, ctx, scene);
  // The aimed thrower needs gravity, drag and wind (no default of theirs
  // depends on the balls); the ball contacts' defaults need the throws.
  set_effects(effects, scene, 0, false);
  read_world(root, scene.model);
  read_net(root, scene);
  const BallDefaults d = read_balls(root, scene.model);
  read_throws(root, scene, d);
  set_effects(effects, scene, scene.model.throws.size(), !scene.model.capsules.empty());
  read_magnus(root, scene.model);
  read_cell_wind(root, scene.model);
  read_monitor(root, scene.model);
  read_view(root, scene, folder);
  root.finish();
  warn_shape_keys(doc, ctx, scene);
  return scene;
}

toml::table parse(const std::string& text, const std::string& name) {
  if (const auto bad = toml_guard(text))
    throw SceneError(name + ":" + std::to_string(bad->line) + ":" + std::to_string(bad->column) + ": " + bad->message);
  try {
    return toml::parse(text, name);
  } catch (const toml::parse_error& e) {
    std::ostringstream o;
    o << name << ":" << e.source().begin.line << ":" << e.source().begin.column << ": " << e.description();
    throw SceneError(o.str());
  }
}

}  // namespace

Scene load_scene_text(const std::string& text, const std::string& name, const std::vector<std::string>& overrides) {
  toml::table doc = parse(text, name);
  return load(doc, name, overrides);
}

Scene load_scene(const std::string& path, const std::vector<std::string>& overrides) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SceneError(path + ": cannot open the scene file (does it exist?)");
  std::stringstream text;
  text << in.rdbuf();
  return load_scene_text(text.str(), path, overrides);
}

}  // namespace swish
