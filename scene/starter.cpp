#include "scene/starter.hpp"

#include <map>
#include <sstream>
#include <stdexcept>

#include "scene/data_dir.hpp"
#include "scene/scene_keys.hpp"

namespace swish {

namespace {

struct Starter {
  std::string name, what;
  // Key path -> TOML value the starter sets; "throws[]." keys make one throw.
  std::map<std::string, std::string> values;
};

const std::vector<Starter>& grid_starters() {
  static const std::vector<Starter> s = {
      {"box",
       "a basket: an open-top box net on a frame with legs, and a ball thrown in",
       {{"simulation.duration_s", "3.0"},
        {"net.shape", "\"box\""},
        {"net.origin_m", "[0.0, 1.0, 0.0]"},
        {"net.size_m", "[2.0, 2.0, 2.0]"},
        {"net.points", "[9, 9, 9]"},
        {"net.faces", "[\"x-\", \"x+\", \"z-\", \"z+\", \"y-\"]"},
        {"net.pins", "[\"top_rim\", \"vertical_edges\"]"},
        {"frame.leg_extension_m", "1.0"},
        {"thrower.count", "1"},
        {"thrower.seed", "1"}}},
      {"goal",
       "a football goal: a box net open at the front, and a shot into it",
       {{"simulation.duration_s", "2.0"},
        {"world.rolling_resistance", "0.15"},
        {"net.shape", "\"box\""},
        {"net.origin_m", "[0.0, 0.5, 0.0]"},
        {"net.size_m", "[2.0, 3.0, 7.0]"},
        {"net.points", "[6, 9, 21]"},
        {"net.faces", "[\"x+\", \"y+\", \"z-\", \"z+\"]"},
        {"net.pins", "[\"edges\"]"},
        {"frame.radius_m", "0.06"},
        {"frame.leg_extension_m", "0.0"},
        {"balls.radius_m", "0.11"},
        {"balls.mass_kg", "0.43"},
        {"throws[].position_m", "[-9.0, -0.89, 0.3]"},
        {"throws[].velocity_m_s", "[16.0, 5.5, 0.5]"},
        {"camera.eye_m", "[-6.5, 2.0, 5.0]"},  // into the open front (-x), which no named view faces
        {"camera.target_m", "[0.0, 0.5, 0.0]"}}},
      {"flat",
       "a trampoline: a flat net pinned along its border, and a ball dropped on it",
       {{"simulation.duration_s", "3.0"},
        {"net.shape", "\"flat\""},
        {"net.origin_m", "[0.0, 0.0, 0.0]"},
        {"net.size_m", "[2.0, 2.0]"},
        {"net.points", "[17, 17]"},
        {"net.pins", "[\"border\"]"},
        {"net.total_mass_kg", "5.0"},
        {"net.structural.damper_n_s_m", "5.0"},
        {"net.shear.damper_n_s_m", "5.0"},
        {"net.bending.damper_n_s_m", "5.0"},
        {"throws[].position_m", "[0.0, 1.5, 0.0]"}}},
      {"hammock",
       "a hammock: a flat net hung from two bars, and a ball dropped in it",
       {{"simulation.duration_s", "3.0"},
        {"net.shape", "\"flat\""},
        {"net.origin_m", "[0.0, 0.0, 0.0]"},
        {"net.size_m", "[2.0, 1.0]"},
        {"net.points", "[21, 11]"},
        {"net.pins", "[\"edge_x-\", \"edge_x+\"]"},
        {"net.total_mass_kg", "4.0"},
        {"net.structural.damper_n_s_m", "5.0"},
        {"net.shear.damper_n_s_m", "5.0"},
        {"net.bending.damper_n_s_m", "5.0"},
        {"throws[].position_m", "[0.0, 1.5, 0.0]"}}},
  };
  return s;
}

// The round and mesh nets' starters.
const std::vector<Starter>& woven_starters() {
  static const std::vector<Starter> s = {
      {"hoop",
       "a basketball hoop: a tapering net on a round rim, a backboard, and a shot from the free-throw line",
       {{"simulation.integrator", "\"implicit_euler\""},
        {"simulation.duration_s", "2.5"},
        {"simulation.settle_s", "0.5"},
        {"world.ground_y_m", "0.0"},
        {"net.shape", "\"cylinder\""},
        {"net.origin_m", "[0.0, 3.05, 0.0]"},
        {"net.radius_m", "0.2375"},
        {"net.bottom_radius_m", "0.15"},
        {"net.length_m", "0.42"},
        {"net.points", "[12, 6]"},
        {"net.pins", "[\"top\"]"},
        {"net.total_mass_kg", "0.2"},
        {"net.structural.stiffness_n_m", "800.0"},
        {"net.structural.damper_n_s_m", "0.6"},
        {"net.shear.stiffness_n_m", "60.0"},
        {"net.shear.damper_n_s_m", "0.2"},
        {"net.bending.stiffness_n_m", "2.0"},
        {"net.bending.damper_n_s_m", "0.02"},
        {"frame.radius_m", "0.009"},
        {"balls.radius_m", "0.119"},
        {"balls.mass_kg", "0.62"},
        {"throws[].time_s", "0.1"},
        {"throws[].from_m", "[-4.0, 2.1, 0.0]"},
        {"throws[].target_m", "[0.0, 3.05, 0.0]"},
        {"throws[].apex_m", "4.25"},
        {"obstacles[].shape", "\"box\""},
        {"obstacles[].center_m", "[0.4055, 3.435, 0.0]"},
        {"obstacles[].size_m", "[0.05, 1.07, 1.83]"},
        {"obstacles[].color", "[0.93, 0.93, 0.95]"},
        {"camera.eye_m", "[-3.2, 3.2, 2.6]"},  // from the shooter's side: the named views look from behind the board
        {"camera.target_m", "[0.15, 2.85, 0.0]"},
        {"render.string_radius_m", "0.005"},
        {"render.knot_radius_m", "0.007"}}},
      {"disc",
       "a round trampoline: a disc net pinned round its border, and a ball dropped on it",
       {{"simulation.integrator", "\"implicit_euler\""},
        {"simulation.duration_s", "3.0"},
        {"net.shape", "\"disc\""},
        {"net.origin_m", "[0.0, 0.0, 0.0]"},
        {"net.radius_m", "1.5"},
        {"net.points", "[8, 32]"},
        {"net.pins", "[\"border\"]"},
        {"net.total_mass_kg", "3.0"},
        {"net.structural.damper_n_s_m", "5.0"},
        {"net.shear.damper_n_s_m", "5.0"},
        {"net.bending.damper_n_s_m", "5.0"},
        {"throws[].position_m", "[0.0, 1.5, 0.0]"}}},
      {"mesh",
       "a net from a mesh file (swish's own hoop net of diamonds: put yours in its place), and a ball dropped in",
       {{"simulation.integrator", "\"implicit_euler\""},
        {"simulation.duration_s", "2.0"},
        {"net.shape", "\"mesh\""},
        {"net.mesh", "MESH"},
        {"net.mesh_translation_m", "[0.0, 3.05, 0.0]"},
        {"net.pins", "[\"top_loop\"]"},
        {"net.total_mass_kg", "0.2"},
        {"net.structural.stiffness_n_m", "800.0"},
        {"net.structural.damper_n_s_m", "0.6"},
        {"net.shear.stiffness_n_m", "60.0"},
        {"net.shear.damper_n_s_m", "0.2"},
        {"net.bending.stiffness_n_m", "2.0"},
        {"net.bending.damper_n_s_m", "0.02"},
        {"frame.radius_m", "0.009"},
        {"balls.radius_m", "0.119"},
        {"balls.mass_kg", "0.62"},
        {"throws[].from_m", "[-3.0, 2.2, 0.0]"},
        {"throws[].target_m", "[0.0, 3.05, 0.0]"},
        {"throws[].apex_m", "3.8"},
        {"camera.eye_m", "[-1.5, 3.5, 1.3]"},  // a net taller than wide, and the shot's side
        {"camera.target_m", "[0.0, 2.9, 0.0]"},
        {"render.string_radius_m", "0.005"},
        {"render.knot_radius_m", "0.007"}}},
  };
  return s;
}

// Every starter: the grid nets', then the woven ones.
const std::vector<Starter>& starters() {
  static const std::vector<Starter> all = [] {
    std::vector<Starter> v = grid_starters();
    v.insert(v.end(), woven_starters().begin(), woven_starters().end());
    return v;
  }();
  return all;
}

// "# kg; default 0.2; each knot's mass" (what a line's comment says).
std::string about(const SceneKey& k, bool set) {
  std::string s = k.unit.empty() ? "" : k.unit + "; ";
  if (set || !k.default_note.empty()) s += "default " + k.default_text() + "; ";
  s += k.meaning;
  if (k.nets != kAnyNet) s += " (" + net_use_text(k.nets) + " nets)";
  return s;
}

// What a key without a fixed default shows in its comment.
std::string placeholder(const SceneKey& k) {
  switch (k.type) {
    case KeyType::kBoolean:
      return "true";
    case KeyType::kVec3:
      return "[x, y, z]";
    case KeyType::kText:
      return "\"file\"";
    case KeyType::kNumbers:
    case KeyType::kStrings:
      return "[...]";
    default:
      return "<" + (k.unit.empty() ? std::string("number") : k.unit) + ">";
  }
}

void write_line(std::ostream& o, const std::string& text, const std::string& comment) {
  o << text;
  if (text.size() < 34) o << std::string(34 - text.size(), ' ');
  o << " # " << comment << "\n";
}

void write_section(std::ostream& o, const SceneSection& sec, const Starter& st, bool defaults_written) {
  const bool array = sec.path.find("[]") != std::string::npos;
  const std::string header = array ? "[[" + sec.path.substr(0, sec.path.size() - 2) + "]]" : "[" + sec.path + "]";
  bool any_set = false;
  for (const SceneKey& k : scene_keys())
    if (k.section() == sec.path && st.values.count(k.path)) any_set = true;
  // A [thrower] or [[throws]] header alone throws a ball: without values of
  // the starter's, the section is a comment too.
  const bool active = any_set || (!array && sec.path != "thrower");
  o << "\n" << (active ? "" : "# ") << header << "  # " << sec.meaning << "\n";
  for (const SceneKey& k : scene_keys()) {
    if (k.section() != sec.path) continue;
    const auto v = st.values.find(k.path);
    if (v != st.values.end()) {
      write_line(o, k.name() + " = " + v->second, about(k, true));
    } else if (const std::string d = k.default_toml(); !d.empty()) {
      // Not beside a key the starter sets that it cannot be given with.
      bool excluded = false;
      for (const SceneKey& other : scene_keys())
        if (other.section() == sec.path && other.excludes == k.name() && st.values.count(other.path)) excluded = true;
      write_line(o, (active && defaults_written && !excluded ? "" : "# ") + k.name() + " = " + d, about(k, false));
    } else {
      write_line(o, "# " + k.name() + " = " + placeholder(k), about(k, false));
    }
  }
}

}  // namespace

const std::vector<std::string>& starter_nets() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const Starter& s : starters()) n.push_back(s.name);
    return n;
  }();
  return names;
}

std::string starter_scene(const std::string& net, bool defaults_written) {
  const Starter* st = nullptr;
  for (const Starter& s : starters())
    if (s.name == net) st = &s;
  if (!st) {
    std::string names;
    for (const std::string& n : starter_nets()) names += (names.empty() ? "" : ", ") + n;
    throw std::invalid_argument("no starter net \"" + net + "\" (" + names + ")");
  }
  Starter filled = *st;
  // The mesh starter names swish's own mesh, wherever swish's data is.
  for (auto& [key, value] : filled.values)
    if (value == "MESH") value = "\"" + find_data_dir().path + "/assets/nets/hoop_net.obj\"";
  st = &filled;
  std::ostringstream o;
  o << "# A swish scene, " << st->what << ".\n"
    << "# Written by `swish new --net " << st->name << "`: the keys this scene sets are values, every\n"
    << "# other key is a comment at its default (remove the # to change it; a\n"
    << "# commented [section] needs its # removed too). Units are SI and in each\n"
    << "# key's name: _m metres, _s seconds, _kg kilograms, _n_m N/m, _n_s_m N s/m;\n"
    << "# +y is up. `swish keys SECTION` and docs/scene-reference.md say more.\n"
    << "#   swish check THIS.toml\n"
    << "#   swish render THIS.toml -o frames --video THIS.mp4\n";
  for (const SceneSection& sec : scene_sections()) write_section(o, sec, *st, defaults_written);
  return o.str();
}

}  // namespace swish
