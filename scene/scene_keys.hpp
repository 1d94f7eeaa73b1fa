#pragma once
// The one table of scene keys: every key a scene file may hold, with its
// type, unit, default, range and meaning. The loader reads through it (a key
// it reads must be here, and takes its default and range from here), `swish
// keys` prints it, docs/scene-reference.md and `swish new`'s starter scenes
// are made from it, and unknown keys are matched against it.

#include <Eigen/Core>
#include <string>
#include <variant>
#include <vector>

#include "engine/model.hpp"
#include "engine/net_builder.hpp"
#include "scene/table_reader.hpp"

namespace swish {

enum class KeyType : int { kNumber, kInteger, kBoolean, kChoice, kText, kVec3, kNumbers, kStrings };

// Which nets a key does something for: any (0), or a bit per shape.
using NetUse = unsigned;
inline constexpr NetUse kAnyNet = 0;
constexpr NetUse net_use(NetShape s) { return 1u << static_cast<unsigned>(s); }
inline bool used_by(NetUse u, NetShape s) { return u == kAnyNet || (u & net_use(s)) != 0; }
// "box", "cylinder and disc": the shapes, for messages.
std::string net_use_text(NetUse u);

// A default: none (monostate: the key is required, or its default depends on
// the scene and `SceneKey::default_note` says how), or the value.
using KeyValue = std::variant<std::monostate, double, int, bool, std::string, Eigen::Vector3d, std::vector<double>,
                              std::vector<std::string>>;

struct SceneKey {
  std::string path;  // "net.structural.stiffness_n_m"; entries of arrays of tables as "throws[].time_s"
  KeyType type = KeyType::kNumber;
  std::string unit;                  // "N/m"; empty for pure numbers, booleans and names
  KeyValue def;                      // the default
  std::string default_note;          // the default in words where it depends on the scene, or "required"
  Range range;                       // numbers (kNumber, kVec3, kNumbers)
  int lo = 0, hi = 0;                // integers
  std::size_t min_n = 3, max_n = 3;  // kNumbers: how many
  std::vector<std::string> choices;  // kChoice, kStrings
  std::string meaning;               // one line
  NetUse nets = kAnyNet;
  std::string excludes;  // a key of the same section it cannot be given with ("particle_mass_kg")
  // The section's path ("net.structural", "throws[]") and last name.
  std::string section() const;
  std::string name() const;
  // "number", "integer", "[x, y, z]", "one of rk4, midpoint", ...
  std::string type_text() const;
  // "2500", "[0, -9.8, 0]", "\"rk4\"", or the note.
  std::string default_text() const;
  // The default as TOML, or "" when it has none.
  std::string default_toml() const;
  // "non-negative", "between 0 and 1", "" (names and booleans).
  std::string range_text() const;
};

struct SceneSection {
  std::string path;     // "net.structural"; "throws[]" for an array of tables
  std::string meaning;  // one line
};

const std::vector<SceneKey>& scene_keys();

// An effect's default when [effects] does not name it: gravity, springs,
// dampers and net-ground contact on; the ball contacts and spin on when the
// scene has the balls (two for ball_ball) and, for ball_frame, a frame they
// can meet; drag, wind, Magnus, cell wind and the strain limit off. `why`
// gets the reason in a few words ("default: 3 balls").
bool effect_default(Effect e, std::size_t balls, bool frame, bool obstacles, std::string* why = nullptr);
const std::vector<SceneSection>& scene_sections();
// "simulation, effects, ..., monitor": the sections' paths, for messages.
std::string scene_section_list();

// The key at `path` ("throws.0.time_s" and "throws[].time_s" alike), or null.
const SceneKey* find_scene_key(const std::string& path);
// The path with array indices as "[]" ("throws.2.mass_kg" -> "throws[].mass_kg").
std::string canonical_key_path(const std::string& path);

// The nearest key of `section` to a misspelt `name` (a key's name with or
// without its unit suffix counts: "stifness" finds "stiffness_n_m"), else a
// key of that name in another section, as its full path; "" when neither.
std::string suggest_key(const std::string& section, const std::string& name);

// The table as text: every key of `section` (and its sub-sections; all when
// empty), as `swish keys` prints it, or as Markdown (docs/scene-reference.md).
// Throws std::invalid_argument naming the sections when `section` is none.
std::string describe_keys(const std::string& section);
std::string keys_markdown();

}  // namespace swish
