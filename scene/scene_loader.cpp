#include "scene/scene_loader.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <fstream>
#include <numbers>
#include <optional>
#include <sstream>

#include "engine/effects/cell_wind.hpp"
#include "engine/effects/magnus.hpp"
#include "engine/monitor.hpp"
#include "engine/simulation.hpp"
#include "engine/thrower.hpp"
#include "io/text_io.hpp"
#include "scene/camera_fit.hpp"
#include "scene/data_dir.hpp"
#include "scene/net_reader.hpp"
#include "scene/obstacle_reader.hpp"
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
  if (m.dt_s > 1.0) t->error("dt_s", "a step of more than 1 s is not a time step");
  scene.duration_s = t->number("duration_s");
  scene.settle_s = t->number("settle_s");
  if (t->has("settle_s")) scene.located["simulation.settle_s"] = t->location("settle_s");
  m.cg_tolerance = t->number("cg_tolerance");
  m.cg_max_iterations = t->integer("cg_max_iterations");
  m.lg_iterations = t->integer("iterations");
  m.lg_chebyshev = t->boolean("chebyshev");
  m.lg_anderson = t->integer("anderson");
  m.lg_tolerance_m = t->number("tolerance_m");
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
void set_effects(const NamedEffects& named, Scene& scene, std::size_t balls, bool frame, bool obstacles) {
  std::vector<Effect> on;
  for (int e = 0; e < kEffectCount; ++e) {
    std::string why;
    const bool def = effect_default(static_cast<Effect>(e), balls, frame, obstacles, &why);
    if (!named[e]) scene.effect_why[e] = why;
    if (named[e].value_or(def)) on.push_back(static_cast<Effect>(e));
  }
  scene.model.set_effects(on);
}

void read_world(TableReader& root, Model& m, bool& allow_start_overlaps) {
  auto t = root.table("world");
  if (!t) return;
  allow_start_overlaps = t->boolean("allow_start_overlaps");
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

// A throw and the place that gave it ("scene.toml:30:14: throws.2.position_m"),
// for what is said of where its ball starts.
struct PlacedThrow {
  Throw th;
  std::string at, key;     // "scene.toml:30:14: " and "throws.2.position_m"
  bool read_clean = true;  // read without a mistake (a position read as its default is not checked)
  // A shot: what its velocity was solved for, to say how near it passes.
  bool shot = false;
  ThrowerSpec flight;
};

// What a thrown ball flies through, for solving its launch: gravity, and
// the linear drag of still air and of the wind.
ThrowerSpec flight_of(const Model& m) {
  ThrowerSpec spec;
  spec.gravity_m_s2 = m.has(Effect::kGravity) ? m.gravity_m_s2 : Eigen::Vector3d::Zero();
  if (m.has(Effect::kAirDrag)) spec.drag_n_s_m += m.air_drag_n_s_m;
  if (m.has(Effect::kWind)) {
    spec.drag_n_s_m += m.wind_drag_n_s_m;
    spec.drag_force_n = m.wind_drag_n_s_m * m.wind_m_s;
  }
  return spec;
}

// A shot's launch: from from_m through target_m, peaking at apex_m (drag
// aside) or taking flight_s; false (the mistake noted) when it cannot.
bool read_shot(TableReader& t, const Model& m, Throw& th, ThrowerSpec& flight) {
  for (const char* key : {"position_m", "velocity_m_s"})
    if (t.has(key)) {
      t.check(key);
      t.error(key, std::string("a shot (from_m, target_m) has its ") + key + " solved; give one or the other");
    }
  if (!t.has("from_m") || !t.has("target_m")) {
    t.error(t.has("from_m") ? "from_m" : "target_m", "a shot needs from_m and target_m");
    return false;
  }
  th.position_m = t.vec3("from_m", Eigen::Vector3d::Zero());
  const Eigen::Vector3d target = t.vec3("target_m", Eigen::Vector3d::Zero());
  flight = flight_of(m);
  flight.mass_kg = th.mass_kg;
  flight.target_m = target;
  const bool apex = t.has("apex_m");
  if (apex == t.has("flight_s")) {
    t.error(apex ? "flight_s" : "target_m", "a shot needs apex_m or flight_s (one of them)");
    return false;
  }
  if (apex) {
    const double y = t.number("apex_m", 0.0);
    const auto metres = [](double v) {
      std::ostringstream o;
      o << v << " m";
      return o.str();
    };
    if (flight.gravity_m_s2.y() >= 0.0) {
      t.error("apex_m", "a path has an apex only under gravity (effects.gravity is off): give flight_s");
      return false;
    }
    if (y < th.position_m.y() || y < target.y()) {
      const bool start = y < th.position_m.y();
      t.error("apex_m", "apex_m " + metres(y) + " is below the shot's " + (start ? "start" : "target") + " at y " +
                            metres(start ? th.position_m.y() : target.y()) +
                            ": no path from from_m through target_m peaks there (raise apex_m, or give flight_s)");
      return false;
    }
    flight.apex_above_target_m = y - target.y();
    flight.flight_s = 0.0;
  } else {
    flight.flight_s = t.number("flight_s", 1.0);
  }
  th.velocity_m_s = aimed_velocity(flight, th.position_m);
  return true;
}

std::vector<PlacedThrow> read_throws(TableReader& root, Scene& scene, const BallDefaults& d) {
  Model& m = scene.model;
  std::vector<PlacedThrow> throws;
  // The seeded throws aim at the net and fly through the world: read with a
  // mistake anywhere before them, their places are not the scene's.
  const std::size_t mistakes_before = root.context().error_count();
  if (auto t = root.table("thrower")) {
    ThrowerSpec spec = flight_of(m);
    spec.seed = static_cast<std::uint32_t>(t->integer("seed"));
    spec.count = t->integer("count");
    spec.first_s = t->number("first_s");
    spec.interval_s = t->number("interval_s");
    spec.aim_m = t->vec3("aim_m", scene.net.origin_m);
    spec.radius_m = d.radius_m;
    spec.mass_kg = d.mass_kg;
    const std::string rule = t->choice("rule");
    spec.rule = rule == "aimed" ? ThrowRule::kAimed : rule == "shots" ? ThrowRule::kShots : ThrowRule::kReference;
    spec.apex_above_target_m = t->number("apex_above_rim_m");
    spec.flight_s = t->number("flight_s", 0.0);
    spec.from_lo = t->vec3("from_min_m");
    spec.from_hi = t->vec3("from_max_m");
    spec.target_spread_m = t->number("target_spread_m");
    if ((spec.from_lo.array() > spec.from_hi.array()).any())
      t->error("from_max_m", "the box's from_max_m must be at least its from_min_m on each axis");
    if (spec.rule == ThrowRule::kReference)
      for (const char* key : {"apex_above_rim_m", "flight_s"})
        if (t->has(key)) t->error(key, "only the aimed rule takes it (thrower.rule = \"aimed\")");
    // Keys another rule reads: a warning, as another shape's keys are.
    auto unused = [&](const char* key, const char* who) {
      if (t->has(key))
        scene.warnings.push_back(t->location(key) + "thrower." + key + " does nothing under the " + rule + " rule (" +
                                 who + " only); ignored");
    };
    if (spec.rule == ThrowRule::kReference) unused("target_m", "aimed and shots");
    if (spec.rule != ThrowRule::kShots)
      for (const char* key : {"from_min_m", "from_max_m", "target_spread_m"}) unused(key, "shots");
    if (spec.rule == ThrowRule::kShots) unused("aim_m", "aimed and reference");
    if (t->has("apex_above_rim_m") && t->has("flight_s"))
      t->error("flight_s", "give apex_above_rim_m or flight_s, not both");
    spec.target_m = t->vec3("target_m", opening_centre(m));
    t->finish();
    const std::vector<Throw> seeded = seeded_throws(spec);
    const bool clean = mistakes_before == 0 && root.context().error_count() == 0;
    for (std::size_t k = 0; k < seeded.size(); ++k)
      throws.push_back({seeded[k], t->where_table(),
                        "thrower (its throw " + std::to_string(k + 1) + " of " + std::to_string(seeded.size()) + ")",
                        clean, spec.rule != ThrowRule::kReference, spec});
  }
  for (TableReader& t : root.tables("throws")) {
    const std::size_t before = t.context().error_count();
    Throw th;
    th.time_s = t.number("time_s");
    th.spin_rad_s = t.vec3("spin_rad_s");
    th.radius_m = t.number("radius_m", d.radius_m);
    th.mass_kg = t.number("mass_kg", d.mass_kg);
    ThrowerSpec flight;
    const bool shot = t.has("from_m") || t.has("target_m") || t.has("apex_m") || t.has("flight_s");
    if (shot) {
      if (!read_shot(t, m, th, flight)) continue;
    } else {
      th.position_m = t.vec3("position_m", Eigen::Vector3d::Zero());
      if (!t.has("position_m")) {
        t.error("position_m", "a throw needs a position_m (or, for a shot, from_m and target_m)");
        continue;
      }
      th.velocity_m_s = t.vec3("velocity_m_s");
    }
    t.finish();
    const char* start = shot ? "from_m" : "position_m";
    throws.push_back(
        {th, t.location(start), t.path() + "." + start, t.context().error_count() == before, shot, flight});
  }
  std::stable_sort(throws.begin(), throws.end(),
                   [](const PlacedThrow& a, const PlacedThrow& b) { return a.th.time_s < b.th.time_s; });
  m.throws.clear();
  for (const PlacedThrow& p : throws) m.throws.push_back(p.th);
  return throws;
}

std::string metres(double v) {
  std::ostringstream o;
  o.precision(3);
  o << v << " m";
  return o.str();
}

// Bodies that start inside what they collide with: a ball under the ground
// or in another ball thrown at the same time, the net's knots under the
// ground. The contact would fling them out in the first step (or, deep
// enough, hold them on the wrong side), so they are mistakes of the scene,
// unless it says it means them (world.allow_start_overlaps).
std::string num_text(double v) {
  std::ostringstream o;
  o.precision(3);
  o << v;
  return o.str();
}

// How near each solved throw passes its target: exactly, in closed form,
// unless the Magnus lift (which the solve leaves out) bends a spinning ball.
void note_shots(const std::vector<PlacedThrow>& throws, Scene& scene) {
  Model& m = scene.model;
  const MagnusLift* lift = m.has(Effect::kMagnus) ? find_effect<MagnusLift>(m) : nullptr;
  const double s = lift ? lift->coefficient_kg : 0.0;
  double worst = 0.0, spread = 0.0;
  std::size_t seeded = 0;
  for (const PlacedThrow& p : throws) {
    if (!p.shot) continue;
    const double t = aimed_flight_s(p.flight, p.th.position_m);
    const double miss =
        (flight_position(p.flight, p.th.position_m, p.th.velocity_m_s, p.th.spin_rad_s, s, t) - p.flight.target_m)
            .norm();
    if (p.key.starts_with("thrower")) {
      ++seeded;
      // Spread shots aim at points of their own: measured against those
      // only the lift counts, as without a spread.
      spread = p.flight.target_spread_m;
      if (spread == 0.0) worst = std::max(worst, miss);
      continue;
    }
    const Eigen::Vector3d& v = p.th.velocity_m_s;
    const double up = std::atan2(v.y(), std::hypot(v.x(), v.z())) * 180.0 / std::numbers::pi;
    std::ostringstream o;
    o.precision(3);
    o << p.key.substr(0, p.key.rfind('.')) << ": launched at " << v.norm() << " m/s, " << up << " degrees up, " << t
      << " s to its target; ";
    if (miss < 1e-3)
      o << "passes through it";
    else
      o << "misses it by " << miss << " m (the Magnus lift bends it; the solve leaves the lift out)";
    scene.shot_notes.push_back(o.str());
  }
  if (seeded > 0) {
    std::ostringstream o;
    o.precision(3);
    o << "thrower: " << seeded << " solved throws; "
      << (spread > 0.0   ? "each aimed at a point within " + num_text(spread) + " m of target_m in x and z"
          : worst < 1e-3 ? std::string("each passes through its target")
                         : "the worst misses its target by " + num_text(worst) + " m (Magnus lift)");
    scene.shot_notes.push_back(o.str());
  }
}

// simulation.settle_s: the net hangs under the scene's effects (no balls)
// for that long; where it got to, and how fast it moves there, is where the
// run starts. A net that blows up meanwhile stops the command as any
// unstable run does (exit 1), saying it was while settling.
void settle(Scene& scene) {
  Model quiet = scene.model;
  quiet.throws.clear();
  State s = initial_state(quiet);
  Simulation sim(quiet, s);
  try {
    sim.run_until(s, scene.settle_s);
  } catch (const InstabilityError& e) {
    const auto at = scene.located.find("simulation.settle_s");
    throw InstabilityError(e.t_s,
                           "while the net settled (" + (at != scene.located.end() ? at->second : std::string()) +
                               "simulation.settle_s), " + e.symptom,
                           e.cause, e.remedy);
  }
  scene.model.rest_position_m = s.x;
  scene.model.start_velocity_m_s = s.v;
}

void check_starts(TableReader& root, const Scene& scene, const std::vector<PlacedThrow>& throws) {
  const Model& m = scene.model;
  const double ground = m.ground_y_m, slack = m.epsilon_m;
  // The ground's height may be a --set's: say so beside the file's key.
  const std::string* ground_set = root.context().override_of("world.ground_y_m");
  const std::string ground_at = "the ground at y = " + metres(ground) + (ground_set ? " by " + *ground_set : "");
  if (m.has(Effect::kBallGround))
    for (const PlacedThrow& p : throws) {
      if (!p.read_clean) continue;
      const double bottom = p.th.position_m.y() - p.th.radius_m;
      if (bottom >= ground - slack) continue;
      const bool centre_under = p.th.position_m.y() < ground;
      root.context().note(SceneError(p.at + p.key + ": the ball starts " + (centre_under ? "under" : "in") +
                                     " the ground (its centre at y = " + metres(p.th.position_m.y()) + ", radius " +
                                     metres(p.th.radius_m) + ", " + ground_at + "); its centre must be at least y = " +
                                     metres(ground + p.th.radius_m) + " (or set world.allow_start_overlaps = true)"));
    }
  if (m.has(Effect::kBallBall))
    for (std::size_t a = 0; a < throws.size(); ++a)
      for (std::size_t b = a + 1; b < throws.size() && throws[b].th.time_s == throws[a].th.time_s; ++b) {
        if (!throws[a].read_clean || !throws[b].read_clean) continue;
        const Throw &x = throws[a].th, &y = throws[b].th;
        const double gap = (x.position_m - y.position_m).norm() - x.radius_m - y.radius_m;
        if (gap >= -slack) continue;
        root.context().note(SceneError(
            throws[b].at + throws[b].key + ": the ball starts " + metres(-gap) + " into the ball of " + throws[a].key +
            ", thrown at the same time; move one of them (or set world.allow_start_overlaps = true)"));
      }
  const auto origin = scene.located.find("net.origin_m");
  if (m.has(Effect::kNetGround) && m.rest_position_m.cols() > 0 && origin != scene.located.end()) {
    const double low = m.rest_position_m.row(1).minCoeff();
    if (low < ground - slack)
      root.context().note(
          SceneError(origin->second + "net.origin_m: the net's lowest knots start " + metres(ground - low) +
                     " under the ground (at y = " + metres(low) + ", " + ground_at +
                     "); raise net.origin_m or lower world.ground_y_m (or set world.allow_start_overlaps = true)"));
  }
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
  // The camera is fitted to the net, which a scene with mistakes may not
  // have: it is not run anyway.
  if (v.fit_eye && root.context().error_count() == 0) {
    v.framing = framing_points(scene.model, scene.duration_s);
    turn_from_obstacles(v, scene.model.obstacles, 16.0 / 9.0);
    v = framed_view(v, 16.0 / 9.0);
  }
  // A path the scene gives is relative to the scene file; by default
  // swish's own assets/ folder is used, wherever the scene lives.
  const DataDir data = find_data_dir();
  auto asset = [&](std::optional<TableReader>& t, const char* key, const char* def) {
    if (!t || !t->has(key)) return AssetRef{data.path + "/assets/" + def, "", data.path + " (" + data.how + ")", ""};
    std::string rel = t->text(key, def);
    const std::string path = rel.empty() || rel[0] == '/' ? rel : folder + rel;
    // Missing is said here, at the key, with the scene's other mistakes;
    // what a file that is there holds is the asset loader's to judge.
    if (const std::string problem = io::file_problem(path); !problem.empty()) t->error(key, path + ": " + problem);
    return AssetRef{path, std::string("render.") + key, "", t->location(key)};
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
  const NetShape shape = scene.net.shape;
  for (const SceneKey& k : scene_keys()) {
    if (used_by(k.nets, shape)) continue;
    const toml::node* n = doc.at_path(k.path).node();
    if (!n) continue;
    std::string loc = ctx.file + ": ";
    if (const std::string* o = ctx.override_of(k.path))
      loc = *o + ": ";
    else if (n->source().begin.line > 0)
      loc = ctx.file + ":" + std::to_string(n->source().begin.line) + ":" + std::to_string(n->source().begin.column) +
            ": ";
    scene.warnings.push_back(loc + k.path + " does nothing on a " + net_shape_name(shape) + " net (" +
                             net_use_text(k.nets) + " nets only); ignored");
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
  // Each part in its turn; a mistake is noted and the next part read, so
  // that one run says every mistake (the order matters: the effects before
  // the world and the throws, the net before the throws aimed at it and the
  // camera fitted to it, the throws before the ball contacts' defaults).
  ctx.collect([&] { read_simulation(root, scene); });
  NamedEffects effects;
  ctx.collect([&] { effects = read_effects(root, ctx, scene); });
  // The aimed thrower needs gravity, drag and wind (no default of theirs
  // depends on the balls); the ball contacts' defaults need the throws.
  set_effects(effects, scene, 0, false, false);
  bool allow_start_overlaps = false;
  ctx.collect([&] { read_world(root, scene.model, allow_start_overlaps); });
  ctx.collect([&] { read_net(root, scene, folder); });
  BallDefaults d;
  ctx.collect([&] { d = read_balls(root, scene.model); });
  std::vector<PlacedThrow> throws;
  ctx.collect([&] { throws = read_throws(root, scene, d); });
  ctx.collect([&] { read_obstacles(root, scene, folder); });
  set_effects(effects, scene, scene.model.throws.size(), !scene.model.capsules.empty(), !scene.model.obstacles.empty());
  if (!allow_start_overlaps) check_starts(root, scene, throws);
  ctx.collect([&] { read_magnus(root, scene.model); });
  note_shots(throws, scene);
  ctx.collect([&] { read_cell_wind(root, scene.model); });
  ctx.collect([&] { read_monitor(root, scene.model); });
  if (ctx.error_count() == 0 && scene.settle_s > 0.0) ctx.collect([&] { settle(scene); });
  ctx.collect([&] { read_view(root, scene, folder); });
  root.finish();
  ctx.throw_noted();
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
