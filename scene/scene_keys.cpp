#include "scene/scene_keys.hpp"

#include <algorithm>
#include <cctype>
#include <sstream>
#include <stdexcept>

#include "engine/effects/cell_wind.hpp"
#include "engine/effects/magnus.hpp"
#include "engine/model.hpp"
#include "engine/net_builder.hpp"
#include "engine/thrower.hpp"
#include "scene/camera_fit.hpp"
#include "scene/nearest.hpp"
#include "scene/scene_loader.hpp"

namespace swish {

namespace {

// The builders the table is written with: the defaults are the engine's own
// (Model{}, NetSpec{}, ...), so the table cannot drift from them.
SceneKey key(std::string path, KeyType type, std::string unit, KeyValue def, std::string meaning) {
  SceneKey k;
  k.path = std::move(path);
  k.type = type;
  k.unit = std::move(unit);
  k.def = std::move(def);
  k.meaning = std::move(meaning);
  return k;
}
SceneKey number(std::string path, std::string unit, KeyValue def, Range range, std::string meaning) {
  SceneKey k = key(std::move(path), KeyType::kNumber, std::move(unit), std::move(def), std::move(meaning));
  k.range = range;
  return k;
}
SceneKey vec3(std::string path, std::string unit, KeyValue def, Range range, std::string meaning) {
  SceneKey k = key(std::move(path), KeyType::kVec3, std::move(unit), std::move(def), std::move(meaning));
  k.range = range;
  return k;
}
SceneKey integer(std::string path, int def, int lo, int hi, std::string meaning) {
  SceneKey k = key(std::move(path), KeyType::kInteger, "", def, std::move(meaning));
  k.lo = lo;
  k.hi = hi;
  return k;
}
SceneKey flag(std::string path, bool def, std::string meaning) {
  return key(std::move(path), KeyType::kBoolean, "", def, std::move(meaning));
}
SceneKey choice(std::string path, std::string def, std::vector<std::string> choices, std::string meaning) {
  SceneKey k = key(std::move(path), KeyType::kChoice, "", std::move(def), std::move(meaning));
  k.choices = std::move(choices);
  return k;
}
SceneKey with_note(SceneKey k, std::string note) {
  k.default_note = std::move(note);
  return k;
}
SceneKey for_nets(SceneKey k, NetUse nets) {
  k.nets = nets;
  return k;
}
constexpr NetUse kBox = net_use(NetShape::kBox), kFlat = net_use(NetShape::kFlat),
                 kCylinder = net_use(NetShape::kCylinder), kDisc = net_use(NetShape::kDisc),
                 kMesh = net_use(NetShape::kMesh);

std::vector<std::string> integrator_names() {
  std::vector<std::string> out;
  for (int i = 0; i < kIntegratorCount; ++i) out.emplace_back(integrator_name(static_cast<Integrator>(i)));
  return out;
}

std::string toml_list(const std::vector<std::string>& v) {
  std::string s = "[";
  for (const auto& e : v) s += (s.size() > 1 ? ", \"" : "\"") + e + "\"";
  return s + "]";
}

std::string number_text(double v) {
  std::ostringstream o;
  o.precision(15);
  o << v;
  return o.str();
}

void add_simulation(std::vector<SceneKey>& k) {
  const Model m;
  k.push_back(choice("simulation.integrator", integrator_name(m.integrator), integrator_names(),
                     "how each step advances the state (README: Integrators)"));
  k.push_back(number("simulation.dt_s", "s", m.dt_s, Range::positive(), "the time step, at most 1 s"));
  k.push_back(number("simulation.settle_s", "s", 0.0, Range{0.0, 600.0},
                     "the net first hangs under gravity this long, unseen; time 0, the first frame and the throws' "
                     "times count from the end of it"));
  k.push_back(number("simulation.duration_s", "s", Scene().duration_s, Range::non_negative(),
                     "simulated time of a run (--seconds overrides)"));
  k.push_back(number("simulation.cg_tolerance", "", m.cg_tolerance, Range{0.0, 1.0, true, true},
                     "implicit_euler: relative residual its conjugate-gradient solve stops at"));
  k.push_back(integer("simulation.cg_max_iterations", m.cg_max_iterations, 1, 100000,
                      "implicit_euler: most conjugate-gradient iterations a solve may take"));
  k.push_back(integer("simulation.iterations", m.lg_iterations, 1, 10000,
                      "local_global: local-global iterations a step, at most with simulation.tolerance_m (more: "
                      "closer to implicit Euler)"));
  k.push_back(flag("simulation.chebyshev", m.lg_chebyshev,
                   "local_global: Chebyshev acceleration of the iterations (Wang 2015)"));
  k.push_back(integer("simulation.anderson", m.lg_anderson, 0, 50,
                      "local_global: Anderson acceleration's window, the iterates it fits (0: off; on, it replaces "
                      "Chebyshev)"));
  k.push_back(number("simulation.tolerance_m", "m", m.lg_tolerance_m, Range::non_negative(),
                     "local_global: the iterations stop when each knot is estimated within this of the step's "
                     "solution (the last plain update over one minus the measured rate; simulation.iterations caps "
                     "them; 0: they all run)"));
}

void add_effects(std::vector<SceneKey>& k) {
  static const char* const kMeaning[] = {
      "gravity on knots and balls (world.gravity_m_s2)",
      "the net's springs pull (net.structural, net.shear, net.bending)",
      "the springs' dampers (damper_n_s_m)",
      "linear air drag on knots and balls (world.air_drag_n_s_m)",
      "drag relative to moving air (world.wind_m_s, world.wind_drag_n_s_m)",
      "lift on spinning balls (magnus.coefficient_kg)",
      "wind pressure on the net's cells (cell_wind.drag_n_s_m3, world.wind_m_s)",
      "knots meet the ground plane (world.ground_y_m, friction, restitution)",
      "balls meet the ground plane",
      "balls meet each other",
      "balls meet the net's knots, strings and cells",
      "balls meet the frame's bars",
      "balls spin: contacts with friction turn them",
      "no string stretches past (1 + net.max_stretch) times its rest length",
      "balls meet the [[obstacles]]",
      "knots meet the [[obstacles]]",
  };
  static_assert(std::size(kMeaning) == kEffectCount);
  for (int i = 0; i < kEffectCount; ++i) {
    const auto e = static_cast<Effect>(i);
    const std::string path = std::string("effects.") + effect_name(e);
    std::string with, without;
    const bool on_with = effect_default(e, 2, true, true, &with),
               on_without = effect_default(e, 0, false, false, &without);
    if (on_with == on_without)
      k.push_back(flag(path, on_with, kMeaning[i]));
    else
      k.push_back(with_note(key(path, KeyType::kBoolean, "", std::monostate{}, kMeaning[i]),
                            std::string("true when the scene has ") +
                                (e == Effect::kBallBall       ? "two or more balls"
                                 : e == Effect::kBallFrame    ? "balls and a frame (frame.radius_m > 0)"
                                 : e == Effect::kBallObstacle ? "balls and [[obstacles]]"
                                 : e == Effect::kNetObstacle  ? "[[obstacles]]"
                                                              : "balls") +
                                ", else false"));
  }
}

void add_world(std::vector<SceneKey>& k) {
  const Model m;
  k.push_back(vec3("world.gravity_m_s2", "m/s^2", m.gravity_m_s2, Range::any(), "gravity's acceleration (+y is up)"));
  k.push_back(number("world.ground_y_m", "m", m.ground_y_m, Range::any(), "the ground plane's height"));
  k.push_back(number("world.epsilon_m", "m", m.epsilon_m, Range::non_negative(), "collision tolerance"));
  k.push_back(number("world.restitution", "", m.restitution, Range::unit(), "of the ground and the net, for knots"));
  k.push_back(number("world.friction", "", m.friction, Range::non_negative(), "the ground's friction coefficient"));
  k.push_back(number("world.rest_speed_m_s", "m/s", m.rest_speed_m_s, Range::non_negative(),
                     "approach speeds below this come to rest instead of bouncing"));
  k.push_back(number("world.air_drag_n_s_m", "N s/m", m.air_drag_n_s_m, Range::non_negative(),
                     "effects.air_drag: linear drag per knot and ball"));
  k.push_back(
      vec3("world.wind_m_s", "m/s", m.wind_m_s, Range::any(), "effects.wind, effects.cell_wind: the air's velocity"));
  k.push_back(number("world.wind_drag_n_s_m", "N s/m", m.wind_drag_n_s_m, Range::non_negative(),
                     "effects.wind: drag per knot and ball relative to the wind"));
  k.push_back(number("world.rolling_resistance", "", m.ground_rolling_resistance, Range::non_negative(),
                     "a ball rolling on the ground loses this fraction of its load (grass: 0.15)"));
  k.push_back(flag("world.allow_start_overlaps", false,
                   "true: a ball may start in the ground or in a ball thrown with it, and the net's knots under "
                   "the ground (degenerate input, which the contacts push apart); false: check refuses such a scene"));
  k.push_back(number("magnus.coefficient_kg", "kg", MagnusLift().coefficient_kg, Range::non_negative(),
                     "effects.magnus: S in F = S (omega x v)"));
  k.push_back(number("cell_wind.drag_n_s_m3", "N s/m^3", CellWind().drag_n_s_m3, Range::non_negative(),
                     "effects.cell_wind: pressure per m^2 of cell per m/s of wind across it"));
}

// "box [\"top_rim\", ...]; flat [...]; ...": each shape's named sets.
std::string pin_sets_text() {
  std::string out;
  for (NetShape s : {NetShape::kBox, NetShape::kFlat, NetShape::kCylinder, NetShape::kDisc, NetShape::kMesh})
    out += (out.empty() ? "" : "; ") + std::string(net_shape_name(s)) + " " + toml_list(pin_names(s));
  return out + " and \"loop_0\", \"loop_1\", ... (its open edges' loops)";
}

void add_net_shape(std::vector<SceneKey>& k) {
  const NetSpec n;
  const Model m;
  k.push_back(choice("net.shape", "box", {"box", "flat", "cylinder", "disc", "mesh"},
                     "box: a grid on the faces of a box (basket, goal); flat: a grid in the x-z plane; cylinder: "
                     "rings about a vertical axis, a tube, frustum or cone (a hoop's net); disc: a round flat net "
                     "(a round trampoline); mesh: net.mesh's vertices and edges"));
  k.push_back(for_nets(vec3("net.origin_m", "m", n.origin_m, Range::any(),
                            "box: the grid point (nx/2, ny/2, nz/2), integer halves (the reference's \"init "
                            "position\"; the box's centre for odd counts); flat and disc: the net's centre; "
                            "cylinder: the top ring's centre"),
                       kBox | kFlat | kCylinder | kDisc));
  k.push_back(for_nets(
      with_note(key("net.size_m", KeyType::kNumbers, "m", std::vector<double>{n.size_m.x(), n.size_m.y(), n.size_m.z()},
                    "the extent: box [x, y, z]; flat [x, z]"),
                "box [" + number_text(n.size_m.x()) + ", " + number_text(n.size_m.y()) + ", " +
                    number_text(n.size_m.z()) + "]; flat [" + number_text(n.size_m.x()) + ", " +
                    number_text(n.size_m.z()) + "]"),
      kBox | kFlat));
  k.back().range = Range::positive();
  k.back().min_n = 2;
  k.push_back(for_nets(with_note(key("net.points", KeyType::kNumbers, "", std::monostate{},
                                     "knots, integers 2 to 4096: box [nx, ny, nz] and flat [nx, nz] along each "
                                     "axis; cylinder [around, rings]; disc in rings [rings, spokes], on a grid [n] "
                                     "across"),
                                 "box [" + std::to_string(n.points[0]) + ", " + std::to_string(n.points[1]) + ", " +
                                     std::to_string(n.points[2]) +
                                     "]; cylinder [12, 5]; disc [6, 24] in rings, "
                                     "[15] on a grid; flat: required"),
                       kBox | kFlat | kCylinder | kDisc));
  k.back().range = Range{2.0, 4096.0};
  k.back().min_n = 1;
  SceneKey faces = key("net.faces", KeyType::kStrings, "", n.faces, "the box's faces that have a net");
  faces.choices = face_names();
  k.push_back(for_nets(faces, kBox));
}

// The round shapes' and the mesh's own keys.
void add_woven_shapes(std::vector<SceneKey>& k) {
  const NetSpec n;
  k.push_back(for_nets(
      number("net.radius_m", "m", n.radius_m, Range::positive(), "cylinder: the top ring's radius; disc: its radius"),
      kCylinder | kDisc));
  k.push_back(for_nets(with_note(number("net.bottom_radius_m", "m", std::monostate{}, Range::non_negative(),
                                        "the bottom ring's radius (0: a cone, ending in one knot)"),
                                 "net.radius_m"),
                       kCylinder));
  k.push_back(
      for_nets(number("net.length_m", "m", n.length_m, Range::positive(), "from the top ring down to the bottom one"),
               kCylinder));
  k.push_back(for_nets(flag("net.closed_bottom", n.closed_bottom,
                            "rings inwards close the bottom (a bag); false: open at both ends (a hoop's net)"),
                       kCylinder));
  k.push_back(for_nets(choice("net.layout", "rings", {"rings", "grid"},
                              "rings: a centre knot, rings around it and spokes out; grid: a square grid "
                              "clipped to the circle"),
                       kDisc));
  k.push_back(for_nets(with_note(key("net.mesh", KeyType::kText, "", std::monostate{},
                                     "the net's mesh (OBJ, PLY, STL, glTF/GLB, Collada, ...; relative to the "
                                     "scene file): a knot at each vertex, triangles and quads as faces"),
                                 "required"),
                       kMesh));
  k.push_back(for_nets(number("net.mesh_scale", "", 1.0, Range::positive(),
                              "the mesh's vertices are multiplied by this first (0.01: a mesh in cm)"),
                       kMesh));
  k.push_back(for_nets(vec3("net.mesh_rotation_deg", "deg", Eigen::Vector3d::Zero(), Range::any(),
                            "then turned about x, then y, then z (degrees; Blender's +z up is [-90, 0, 0])"),
                       kMesh));
  k.push_back(
      for_nets(vec3("net.mesh_translation_m", "m", Eigen::Vector3d::Zero(), Range::any(), "then moved"), kMesh));
  k.push_back(for_nets(
      number("net.weld_m", "m", 1e-5, Range::non_negative(), "vertices closer than this (after scaling) are one knot"),
      kMesh));
  k.push_back(for_nets(choice("net.triangle_springs", "shear", {"shear", "bending"},
                              "the spring across each edge two triangles share (between their far corners) "
                              "takes these constants"),
                       kMesh));
}

// Pins: named sets and selectors.
void add_pins(std::vector<SceneKey>& k) {
  const NetSpec n;
  SceneKey pins = with_note(
      key("net.pins", KeyType::kStrings, "", std::monostate{}, "pinned knots, by named set: " + pin_sets_text()),
      "box " + toml_list(n.pins) +
          "; flat [\"corners\"]; cylinder [\"top\"]; disc "
          "[\"border\"]; mesh [\"top_loop\"]");
  k.push_back(pins);  // its choices depend on the shape: the meaning lists them
  SceneKey pin_knots = with_note(key("net.pin_knots", KeyType::kNumbers, "", std::monostate{},
                                     "more pinned knots, by index (`swish check --knots` lists them)"),
                                 "none");
  pin_knots.range = Range{0.0, 2147483647.0};
  pin_knots.min_n = 1;
  pin_knots.max_n = 1u << 20;
  k.push_back(pin_knots);
  k.push_back(with_note(vec3("net.pin_boxes[].min_m", "m", std::monostate{}, Range::any(), "the box's low corner"),
                        "required"));
  k.push_back(
      with_note(vec3("net.pin_boxes[].max_m", "m", std::monostate{}, Range::any(), "its high corner"), "required"));
  k.push_back(
      with_note(vec3("net.pin_nearest[].point_m", "m", std::monostate{}, Range::any(), "the point"), "required"));
  k.push_back(integer("net.pin_nearest[].count", 1, 1, 1 << 20, "how many of the knots nearest to it are pinned"));
}

// The net's mass and what its strings do.
void add_net_body(std::vector<SceneKey>& k) {
  const NetSpec n;
  const Model m;
  k.push_back(number("net.particle_mass_kg", "kg", n.particle_mass_kg, Range::positive(), "each knot's mass"));
  k.push_back(with_note(number("net.total_mass_kg", "kg", std::monostate{}, Range::positive(),
                               "the net's mass, shared equally by its knots (instead of particle_mass_kg)"),
                        "none: particle_mass_kg"));
  k.back().excludes = "particle_mass_kg";
  k.push_back(flag("net.cells_collide", true, "the cells are a surface: no ball slips through the mesh"));
  k.push_back(number("net.max_stretch", "", m.max_stretch, Range::positive(),
                     "effects.strain_limit: a string may reach (1 + this) times its rest length"));
  k.push_back(number("net.rolling_resistance", "", m.net_rolling_resistance, Range::non_negative(),
                     "a ball rolling on the net loses this fraction of its load to the net's give"));
}

void add_springs(std::vector<SceneKey>& k) {
  const SpringParams p;
  static const char* const kKinds[] = {"structural", "shear", "bending"};
  for (const char* kind : kKinds) {
    const std::string s = std::string("net.") + kind;
    k.push_back(flag(s + ".enabled", p.enabled, "whether the net has springs of this kind"));
    k.push_back(number(s + ".stiffness_n_m", "N/m", p.stiffness_n_m, Range::non_negative(), "Hooke constant ks"));
    k.push_back(number(s + ".damper_n_s_m", "N s/m", p.damper_n_s_m, Range::non_negative(),
                       "damper coefficient kd along the spring"));
  }
  SceneKey knots = with_note(key("net.ties[].knots", KeyType::kNumbers, "", std::monostate{},
                                 "the two knots (indices) the extra spring joins"),
                             "required");
  knots.range = Range{0.0, 2147483647.0};
  knots.min_n = knots.max_n = 2;
  k.push_back(knots);
  k.push_back(with_note(number("net.ties[].rest_m", "m", std::monostate{}, Range::non_negative(), "its rest length"),
                        "the knots' distance at the start"));
  k.push_back(choice("net.ties[].kind", "structural", {"structural", "shear", "bending"},
                     "whose stiffness and damper it takes"));
  const NetSpec n;
  k.push_back(number("frame.radius_m", "m", n.frame_radius_m, Range::non_negative(),
                     "the frame's bars along the pinned knots (0: no frame)"));
  k.push_back(with_note(key("frame.edges", KeyType::kStrings, "", std::monostate{},
                            "which pinned edges get bars: box \"x-y+\" (the edge along z at x's low end and y's "
                            "high end; a goal's mouth: [\"x-y+\", \"x-z-\", \"x-z+\"]) and the other 11 so named; "
                            "flat \"x-\", \"x+\", \"z-\", \"z+\"; cylinder, disc and mesh: pin sets (\"top\", "
                            "\"border\", \"loop_0\", ...), their open edges"),
                        "every pinned edge"));
  k.push_back(for_nets(number("frame.leg_extension_m", "m", n.frame_leg_extension_m, Range::non_negative(),
                              "the box's vertical frame edges reach this far below the net"),
                       net_use(NetShape::kBox)));
  k.push_back(for_nets(flag("frame.legs", n.frame_legs,
                            "a leg from each end of the frame's bars down to the ground (false: the bars "
                            "float, as if hung from above)"),
                       net_use(NetShape::kFlat)));
}

void add_obstacles(std::vector<SceneKey>& k) {
  const Obstacle o;
  k.push_back(with_note(choice("obstacles[].shape", "plane", {"plane", "box", "sphere", "capsule", "mesh"},
                               "plane (point_m, normal), box (center_m, size_m, rotation_deg), sphere (center_m, "
                               "radius_m), capsule (from_m, to_m, radius_m) or mesh (mesh, scale, rotation_deg, "
                               "translation_m)"),
                        "required"));
  k.push_back(number("obstacles[].restitution", "", o.restitution, Range::unit(), "how much of a bounce it returns"));
  k.push_back(
      number("obstacles[].friction", "", o.friction, Range::non_negative(), "its Coulomb friction coefficient"));
  k.push_back(vec3("obstacles[].color", "RGB 0-1", Eigen::Vector3d(0.55, 0.56, 0.6), Range::unit(), "its colour"));
  k.push_back(
      with_note(vec3("obstacles[].point_m", "m", std::monostate{}, Range::any(), "plane: a point on it"), "required"));
  k.push_back(with_note(vec3("obstacles[].normal", "", std::monostate{}, Range::any(),
                             "plane: its normal, out of the solid side (any length but zero)"),
                        "required"));
  k.push_back(with_note(vec3("obstacles[].center_m", "m", std::monostate{}, Range::any(), "box, sphere: its centre"),
                        "required"));
  k.push_back(with_note(
      vec3("obstacles[].size_m", "m", std::monostate{}, Range::positive(), "box: its sizes along its own x, y, z"),
      "required"));
  k.push_back(vec3("obstacles[].rotation_deg", "deg", Eigen::Vector3d::Zero(), Range::any(),
                   "box, mesh: turned about x, then y, then z (degrees)"));
  k.push_back(
      with_note(number("obstacles[].radius_m", "m", std::monostate{}, Range::positive(), "sphere, capsule: its radius"),
                "required"));
  k.push_back(with_note(vec3("obstacles[].from_m", "m", std::monostate{}, Range::any(), "capsule: one end of its axis"),
                        "required"));
  k.push_back(
      with_note(vec3("obstacles[].to_m", "m", std::monostate{}, Range::any(), "capsule: the other end"), "required"));
  k.push_back(with_note(key("obstacles[].mesh", KeyType::kText, "", std::monostate{},
                            "mesh: the file (any mesh assimp reads; relative to the scene file), a two-sided surface"),
                        "required"));
  k.push_back(number("obstacles[].scale", "", 1.0, Range::positive(), "mesh: its vertices multiplied by this first"));
  k.push_back(vec3("obstacles[].translation_m", "m", Eigen::Vector3d::Zero(), Range::any(), "mesh: then moved"));
}

void add_balls(std::vector<SceneKey>& k) {
  const ThrowerSpec t;
  const Model m;
  k.push_back(
      number("balls.radius_m", "m", t.radius_m, Range::positive(), "every ball's radius unless its throw says"));
  k.push_back(number("balls.mass_kg", "kg", t.mass_kg, Range::positive(), "every ball's mass unless its throw says"));
  k.push_back(number("balls.restitution", "", m.ball_restitution, Range::unit(),
                     "ball-ball, ball-net, ball-frame, ball-ground"));
  k.push_back(
      number("balls.friction", "", m.ball_friction, Range::non_negative(), "ball contact friction coefficient"));
  k.push_back(integer("thrower.seed", static_cast<int>(t.seed), 0, 2147483647, "the throws' random seed"));
  k.push_back(integer("thrower.count", t.count, 0, 100000, "how many balls are thrown"));
  k.push_back(number("thrower.first_s", "s", t.first_s, Range::non_negative(), "time of the first throw"));
  k.push_back(number("thrower.interval_s", "s", t.interval_s, Range::positive(), "time between throws"));
  k.push_back(with_note(vec3("thrower.aim_m", "m", std::monostate{}, Range::any(),
                             "the reference rule's aim; throws start at aim + (5..9, 5..9, 0..4) m"),
                        "net.origin_m"));
  k.push_back(choice("thrower.rule", "aimed", {"aimed", "reference", "shots"},
                     "aimed: velocity solved to drop through the net's opening; reference: the literal "
                     "(aim - 2 start) * 2, which mostly overshoots; shots: from a point drawn in the box "
                     "from_min_m..from_max_m, velocity solved to pass through target_m"));
  k.push_back(
      vec3("thrower.from_min_m", "m", t.from_lo, Range::any(), "shots: the low corner of the box they start in"));
  k.push_back(vec3("thrower.from_max_m", "m", t.from_hi, Range::any(), "shots: its high corner"));
  k.push_back(number("thrower.target_spread_m", "m", t.target_spread_m, Range::non_negative(),
                     "shots: each aims at a point drawn this far (at most, in x and z) from target_m; 0: all at it"));
  k.push_back(with_note(vec3("thrower.target_m", "m", std::monostate{}, Range::any(),
                             "aimed and shots: the point the ball's centre passes through, coming down"),
                        "the centre of the net's top, at its height"));
  k.push_back(number("thrower.apex_above_rim_m", "m", t.apex_above_target_m, Range::non_negative(),
                     "aimed: the ball's path peaks this far above the opening"));
  k.push_back(with_note(number("thrower.flight_s", "s", std::monostate{}, Range::positive(),
                               "aimed: time to the opening (instead of apex_above_rim_m)"),
                        "none: apex_above_rim_m"));
  k.back().excludes = "apex_above_rim_m";
  k.push_back(number("throws[].time_s", "s", 0.0, Range::non_negative(), "when the ball enters"));
  k.push_back(with_note(vec3("throws[].position_m", "m", std::monostate{}, Range::any(), "where it enters"),
                        "required, or from_m for a shot"));
  k.push_back(with_note(vec3("throws[].from_m", "m", std::monostate{}, Range::any(),
                             "a shot: where it starts (with target_m, and apex_m or flight_s; its velocity is solved)"),
                        "none: not a shot"));
  k.back().excludes = "velocity_m_s";
  k.push_back(with_note(
      vec3("throws[].target_m", "m", std::monostate{}, Range::any(), "a shot: the point its centre passes through"),
      "required for a shot"));
  k.push_back(with_note(number("throws[].apex_m", "m", std::monostate{}, Range::any(),
                               "a shot: the height its path peaks at (drag aside)"),
                        "none: flight_s"));
  k.push_back(with_note(number("throws[].flight_s", "s", std::monostate{}, Range::positive(),
                               "a shot: the time it takes to the target (instead of apex_m)"),
                        "none: apex_m"));
  k.back().excludes = "apex_m";
  k.push_back(vec3("throws[].velocity_m_s", "m/s", Eigen::Vector3d::Zero().eval(), Range::any(), "its velocity"));
  k.push_back(
      vec3("throws[].spin_rad_s", "rad/s", Eigen::Vector3d::Zero().eval(), Range::any(), "its angular velocity"));
  k.push_back(
      with_note(number("throws[].radius_m", "m", std::monostate{}, Range::positive(), "its radius"), "balls.radius_m"));
  k.push_back(
      with_note(number("throws[].mass_kg", "kg", std::monostate{}, Range::positive(), "its mass"), "balls.mass_kg"));
}

void add_view(std::vector<SceneKey>& k) {
  const ViewSpec v;
  const Model m;
  k.push_back(with_note(vec3("camera.eye_m", "m", std::monostate{}, Range::any(), "the camera's position"),
                        "fitted: the net, the frame and the throws' flights in view from camera.view"));
  k.push_back(with_note(vec3("camera.target_m", "m", std::monostate{}, Range::any(), "the point it looks at"),
                        "fitted with the eye; net.origin_m when eye_m is given"));
  k.push_back(choice("camera.view", v.camera_view, camera_view_names(),
                     "the direction a fitted eye looks from: three_quarter (from +x +z, 30 degrees above), front "
                     "(from +z), side (from +x), top, each turned round in x or z where an obstacle stands in the way; "
                     "nothing when eye_m is given"));
  k.push_back(number("camera.fov_deg", "degrees", v.fov_deg, Range{1.0, 170.0}, "vertical field of view"));
  const char* const kAssets[][3] = {{"ball_mesh", "ball.obj", "the balls' mesh (any format assimp reads)"},
                                    {"ball_texture", "ball.png", "the balls' texture (PNG)"},
                                    {"frame_mesh", "cylinder.obj", "one bar of the frame, a unit cylinder along y"},
                                    {"ground_texture", "ground.png", "the ground's texture (PNG), tiled"}};
  for (const auto& a : kAssets)
    k.push_back(with_note(key(std::string("render.") + a[0], KeyType::kText, "", std::monostate{},
                              std::string(a[2]) + "; a path relative to the scene file"),
                          std::string("swish's own assets/") + a[1]));
  k.push_back(flag("render.draw_structural", v.draw_springs[0], "draw the structural strings"));
  k.push_back(flag("render.draw_shear", v.draw_springs[1], "draw the shear strings"));
  k.push_back(flag("render.draw_bending", v.draw_springs[2], "draw the bending strings"));
  k.push_back(flag("render.draw_knots", v.draw_knots, "draw the knots"));
  k.push_back(number("render.string_radius_m", "m", v.string_radius_m, Range::positive(), "a drawn string's radius"));
  k.push_back(number("render.knot_radius_m", "m", v.knot_radius_m, Range::positive(), "a drawn knot's radius"));
  k.push_back(vec3("render.string_color", "RGB 0-1", v.string_color, Range::unit(), "the strings' colour"));
  k.push_back(vec3("render.knot_color", "RGB 0-1", v.knot_color, Range::unit(), "the knots' colour"));
  k.push_back(vec3("render.frame_color", "RGB 0-1", v.frame_color, Range::unit(), "the frame's colour"));
  k.push_back(number("render.ground_tile_m", "m", v.ground_tile_m, Range::positive(),
                     "one repeat of the ground texture per this many metres"));
  const MonitorSettings s = m.monitor;
  k.push_back(flag("monitor.enabled", s.enabled, "the stability monitor stops a run that blows up"));
  k.push_back(number("monitor.max_speed_m_s", "m/s", s.max_speed_m_s, Range::positive(),
                     "any knot or ball faster than this stops the run"));
  k.push_back(number("monitor.energy_growth_j", "J", s.energy_growth_j, Range::non_negative(),
                     "allowed energy growth beyond the start and what was put in ..."));
  k.push_back(number("monitor.energy_growth_fraction", "", s.energy_growth_fraction, Range::non_negative(),
                     "... plus this fraction of the energy budget"));
  k.push_back(integer("monitor.energy_every_steps", s.energy_every_steps, 1, 1000000,
                      "the energy is checked every this many steps"));
}

std::vector<SceneKey> build_keys() {
  std::vector<SceneKey> k;
  add_simulation(k);
  add_effects(k);
  add_world(k);
  add_net_shape(k);
  add_woven_shapes(k);
  add_pins(k);
  add_net_body(k);
  add_springs(k);
  add_balls(k);
  add_obstacles(k);
  add_view(k);
  return k;
}

}  // namespace

bool effect_default(Effect e, std::size_t balls, bool frame, bool obstacles, std::string* why) {
  std::string reason = "default";
  bool on = false;
  switch (e) {
    case Effect::kGravity:
    case Effect::kSprings:
    case Effect::kDampers:
    case Effect::kNetGround:
      on = true;
      break;
    case Effect::kBallGround:
    case Effect::kBallNet:
    case Effect::kBallSpin:
      on = balls > 0;
      reason = on ? "default: the scene has balls" : "default: no balls";
      break;
    case Effect::kBallBall:
      on = balls > 1;
      reason = on ? "default: the scene has balls" : balls ? "default: one ball" : "default: no balls";
      break;
    case Effect::kBallFrame:
      on = balls > 0 && frame;
      reason = on ? "default: balls and a frame" : balls ? "default: no frame" : "default: no balls";
      break;
    case Effect::kBallObstacle:
      on = balls > 0 && obstacles;
      reason = on ? "default: balls and obstacles" : balls ? "default: no obstacles" : "default: no balls";
      break;
    case Effect::kNetObstacle:
      on = obstacles;
      reason = on ? "default: the scene has obstacles" : "default: no obstacles";
      break;
    default:
      break;
  }
  if (why) *why = reason;
  return on;
}

std::string SceneKey::section() const {
  const auto dot = path.find_last_of('.');
  return dot == std::string::npos ? "" : path.substr(0, dot);
}

std::string SceneKey::name() const {
  const auto dot = path.find_last_of('.');
  return dot == std::string::npos ? path : path.substr(dot + 1);
}

std::string SceneKey::type_text() const {
  auto names = [&] {
    std::string s;
    for (const auto& c : choices) s += (s.empty() ? "\"" : ", \"") + c + "\"";
    return s;
  };
  switch (type) {
    case KeyType::kNumber:
      return "number";
    case KeyType::kInteger:
      return "integer";
    case KeyType::kBoolean:
      return "boolean";
    case KeyType::kChoice:
      return "one of " + names();
    case KeyType::kText:
      return "string";
    case KeyType::kVec3:
      return "[x, y, z]";
    case KeyType::kNumbers:
      return min_n == max_n ? std::to_string(min_n) + " numbers"
                            : std::to_string(min_n) + " or " + std::to_string(max_n) + " numbers";
    case KeyType::kStrings:
      return choices.empty() ? "list of names" : "list of " + names();
  }
  return "?";
}

std::string SceneKey::default_toml() const {
  struct Visit {
    std::string operator()(std::monostate) const { return ""; }
    std::string operator()(double v) const {
      std::string s = number_text(v);
      if (s.find_first_of(".e") == std::string::npos) s += ".0";
      return s;
    }
    std::string operator()(int v) const { return std::to_string(v); }
    std::string operator()(bool v) const { return v ? "true" : "false"; }
    std::string operator()(const std::string& v) const { return "\"" + v + "\""; }
    std::string operator()(const Eigen::Vector3d& v) const {
      return "[" + (*this)(v.x()) + ", " + (*this)(v.y()) + ", " + (*this)(v.z()) + "]";
    }
    std::string operator()(const std::vector<double>& v) const {
      std::string s = "[";
      for (double e : v) s += (s.size() > 1 ? ", " : "") + (*this)(e);
      return s + "]";
    }
    std::string operator()(const std::vector<std::string>& v) const { return toml_list(v); }
  };
  return std::visit(Visit{}, def);
}

std::string SceneKey::default_text() const { return default_note.empty() ? default_toml() : default_note; }

std::string SceneKey::range_text() const {
  switch (type) {
    case KeyType::kNumber:
    case KeyType::kVec3:
    case KeyType::kNumbers:
      return range.describe();
    case KeyType::kInteger:
      return "between " + std::to_string(lo) + " and " + std::to_string(hi);
    default:
      return "";
  }
}

const std::vector<SceneKey>& scene_keys() {
  static const std::vector<SceneKey> keys = build_keys();
  return keys;
}

const std::vector<SceneSection>& scene_sections() {
  static const std::vector<SceneSection> sections = {
      {"simulation", "the integrator, its step and the run's length"},
      {"effects", "which physical effects are simulated; an effect that is off costs nothing"},
      {"world", "gravity, the ground, contact constants, air and wind"},
      {"magnus", "the Magnus lift on spinning balls"},
      {"cell_wind", "wind pressure on the net's cells"},
      {"net", "the net: its shape, size, knots, pins and mass"},
      {"net.structural", "springs between neighbouring knots"},
      {"net.shear", "springs across each cell's diagonals"},
      {"net.bending", "springs to the knot after next, resisting folds"},
      {"net.ties[]", "extra springs between two chosen knots ([[net.ties]], any number)"},
      {"net.pin_boxes[]", "more pinned knots: those inside an axis-aligned box ([[net.pin_boxes]], any number)"},
      {"net.pin_nearest[]", "more pinned knots: those nearest to a point ([[net.pin_nearest]], any number)"},
      {"frame", "the frame's bars, which balls meet"},
      {"balls", "what every ball is made of, unless its throw says"},
      {"thrower", "seeded throws, one ball every interval (a [thrower] table, even empty, throws count balls)"},
      {"throws[]", "throws given one by one ([[throws]], any number, with or beside the thrower)"},
      {"obstacles[]", "static obstacles the balls and knots meet ([[obstacles]], any number)"},
      {"camera", "where the frames are seen from"},
      {"render", "the assets and what is drawn"},
      {"monitor", "the stability monitor, which stops a run that blows up"},
  };
  return sections;
}

std::string net_use_text(NetUse u) {
  std::vector<std::string> names;
  for (NetShape s : {NetShape::kBox, NetShape::kFlat, NetShape::kCylinder, NetShape::kDisc, NetShape::kMesh})
    if (u & net_use(s)) names.emplace_back(net_shape_name(s));
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i)
    out += (i == 0 ? "" : i + 1 == names.size() ? " and " : ", ") + names[i];
  return out;
}

std::string scene_section_list() {
  std::string names;
  for (const SceneSection& sec : scene_sections()) names += (names.empty() ? "" : ", ") + sec.path;
  return names;
}

std::string canonical_key_path(const std::string& path) {
  std::string out;
  std::size_t start = 0;
  while (start <= path.size()) {
    const std::size_t dot = path.find('.', start);
    const std::string part = path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (!part.empty() && std::all_of(part.begin(), part.end(), [](char c) { return c >= '0' && c <= '9'; }))
      out += "[]";
    else
      out += (out.empty() ? "" : ".") + part;
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return out;
}

const SceneKey* find_scene_key(const std::string& path) {
  const std::string p = canonical_key_path(path);
  for (const SceneKey& k : scene_keys())
    if (k.path == p) return &k;
  return nullptr;
}

std::string suggest_key(const std::string& section, const std::string& name) {
  const std::string s = canonical_key_path(section);
  const std::string prefix = s.empty() ? "" : s + ".";
  // The names that may follow `section`: its keys and its sub-tables.
  std::vector<std::string> known;
  for (const SceneKey& k : scene_keys()) {
    if (k.path.rfind(prefix, 0) != 0) continue;
    std::string next = k.path.substr(prefix.size());
    next = next.substr(0, next.find('.'));
    if (next.size() > 2 && next.compare(next.size() - 2, 2, "[]") == 0) next.resize(next.size() - 2);
    if (std::find(known.begin(), known.end(), next) == known.end()) known.push_back(next);
  }
  if (std::string best = nearest(name, known); !best.empty()) return best;
  for (const SceneKey& k : scene_keys())
    if (k.name() == name) return k.path;
  return "";
}

std::string describe_keys(const std::string& section) {
  std::string s = canonical_key_path(section);
  auto matches = [&](const std::string& p) { return s.empty() || p == s || p.rfind(s + ".", 0) == 0; };
  const auto& secs = scene_sections();
  if (!s.empty() && std::none_of(secs.begin(), secs.end(), [&](const SceneSection& x) { return matches(x.path); }))
    s += "[]";  // "throws" for "throws[]"
  std::ostringstream o;
  bool any = false;
  for (const SceneSection& sec : secs) {
    if (!matches(sec.path)) continue;
    o << (any ? "\n" : "") << "[" << sec.path << "]  " << sec.meaning << "\n";
    any = true;
    std::size_t width = 0;
    for (const SceneKey& k : scene_keys())
      if (k.section() == sec.path) width = std::max(width, k.name().size());
    for (const SceneKey& k : scene_keys()) {
      if (k.section() != sec.path) continue;
      o << "  " << k.name() << std::string(width + 2 - k.name().size(), ' ') << k.type_text();
      if (!k.unit.empty()) o << " (" << k.unit << ")";
      o << " = " << k.default_text();
      if (const std::string r = k.range_text(); !r.empty() && r != "a finite number") o << "; " << r;
      if (k.nets != kAnyNet) o << "; " << net_use_text(k.nets) << " nets only";
      o << "\n  " << std::string(width + 2, ' ') << k.meaning << "\n";
    }
  }
  if (!any) throw std::invalid_argument("no section \"" + section + "\" (sections: " + scene_section_list() + ")");
  return o.str();
}

std::string keys_markdown() {
  std::ostringstream o;
  o << "# Scene file reference\n\n"
    << "<!-- Made by `swish keys --markdown` from the key table in scene/scene_keys.cpp; "
       "`ctest -R cli.scene_reference` fails when this file is stale. -->\n\n"
    << "A scene is a TOML file. Units are SI and in each key's name (`_m` metres,\n"
       "`_kg` kilograms, `_s` seconds, `_n_m` newtons per metre, `_n_s_m` newton\n"
       "seconds per metre); +y is up. Every key is optional unless its default says\n"
       "\"required\"; a key that is not here is an error, with the nearest known key\n"
       "suggested. A key that does nothing for the scene's net (\"box nets only\")\n"
       "is a warning. `swish keys [SECTION]` prints this table; `swish new\n"
       "FILE.toml` writes a starter scene with every key.\n";
  for (const SceneSection& sec : scene_sections()) {
    const bool array = sec.path.size() > 2 && sec.path.compare(sec.path.size() - 2, 2, "[]") == 0;
    o << "\n## " << (array ? "[[" + sec.path.substr(0, sec.path.size() - 2) + "]]" : "[" + sec.path + "]") << "\n\n"
      << static_cast<char>(std::toupper(static_cast<unsigned char>(sec.meaning[0]))) << sec.meaning.substr(1) << ".\n\n"
      << "| key | type | unit | default | range | meaning |\n|---|---|---|---|---|---|\n";
    for (const SceneKey& k : scene_keys()) {
      if (k.section() != sec.path) continue;
      std::string meaning = k.meaning;
      if (k.nets != kAnyNet) meaning += " (" + net_use_text(k.nets) + " nets only)";
      std::string range = k.range_text();
      if (range == "a finite number") range = "";
      o << "| `" << k.name() << "` | " << k.type_text() << " | " << k.unit << " | " << k.default_text() << " | "
        << range << " | " << meaning << " |\n";
    }
  }
  return o.str();
}

}  // namespace swish
