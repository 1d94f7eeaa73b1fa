#include "scene/table_reader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "scene/scene_keys.hpp"

namespace swish {

namespace {

std::string type_name(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::table:
      return "a table";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a number";
    case toml::node_type::boolean:
      return "a boolean";
    default:
      return "a date or time";
  }
}

std::string one_of(const std::vector<std::string>& allowed) {
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
  return list;
}

std::string num(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

}  // namespace

bool Range::contains(double v) const {
  if (std::isnan(v)) return false;
  if (lo_open ? !(v > lo) : !(v >= lo)) return false;
  if (hi_open ? !(v < hi) : !(v <= hi)) return false;
  return true;
}

std::string Range::describe() const {
  const bool has_lo = lo > -kLimit, has_hi = hi < kLimit;
  if (has_lo && has_hi) return "between " + num(lo) + " and " + num(hi);
  if (has_lo) return lo == 0.0 && lo_open ? "positive" : (lo_open ? "above " : "at least ") + num(lo);
  if (has_hi) return (hi_open ? "below " : "at most ") + num(hi);
  return "a finite number";
}

std::string Range::violated_by(double v) const {
  // Every range is capped at +-kLimit (so that sums of values stay finite);
  // a value past the cap is told the cap, not the range's other end.
  const bool below = lo_open ? !(v > lo) : !(v >= lo);
  if (!below && hi >= kLimit && v > hi) return "at most " + num(hi);
  if (below && lo <= -kLimit && v < lo) return "at least " + num(lo);
  return describe();
}

TableReader::TableReader(const toml::table& t, std::string path, const ReadContext& ctx)
    : t_(t), path_(std::move(path)), ctx_(ctx) {}

const std::string* ReadContext::override_of(const std::string& key_path) const {
  // The key itself, or the table above it that a --set gave whole.
  for (std::string p = key_path;;) {
    const auto it = overridden.find(p);
    if (it != overridden.end()) return &it->second;
    const auto dot = p.find_last_of('.');
    if (dot == std::string::npos) return nullptr;
    p.resize(dot);
  }
}

void ReadContext::note(const SceneError& e) const {
  for (const std::string& m : e.messages()) {
    // The same mistake reached twice (a value read again) is told once.
    if (std::find(errors_.begin(), errors_.end(), m) != errors_.end()) continue;
    if (errors_.size() < kMaxErrors)
      errors_.push_back(m);
    else
      ++dropped_;
  }
}

namespace {

// Where a message is: --set ones first (in their order), then the file's by
// line and column, then the file's without a line.
std::pair<long, long> place_of(const std::string& message, const std::string& file) {
  if (message.rfind("--set ", 0) == 0) return {-1, 0};
  if (message.rfind(file + ":", 0) != 0) return {1L << 40, 0};
  long line = 0, col = 0;
  if (std::sscanf(message.c_str() + file.size(), ":%ld:%ld:", &line, &col) != 2) return {1L << 40, 0};
  return {line, col};
}

}  // namespace

void ReadContext::throw_noted() const {
  if (errors_.empty()) return;
  std::vector<std::string> all = errors_;
  // In the file's order, as a compiler lists them (the loader reads its
  // parts in the order they depend on each other).
  std::stable_sort(all.begin(), all.end(),
                   [&](const std::string& a, const std::string& b) { return place_of(a, file) < place_of(b, file); });
  if (error_count() > 1)
    all.push_back(file + ": " + std::to_string(error_count()) + " mistakes" +
                  (dropped_ > 0 ? " (the first " + std::to_string(kMaxErrors) + " shown)" : std::string()) +
                  "; nothing was run");
  throw SceneError(all);
}

std::string TableReader::where(const toml::node* n, const std::string& key) const {
  if (const std::string* o = ctx_.override_of(full(key))) return *o + ": ";
  if (n && n->source().begin.line > 0)
    return ctx_.file + ":" + std::to_string(n->source().begin.line) + ":" + std::to_string(n->source().begin.column) +
           ": ";
  return where_table();
}

std::string TableReader::where_table() const {
  if (const std::string* o = ctx_.override_of(path_)) return *o + ": ";
  // The document's own table has no line of its own: a key missing from it
  // is missing from the file.
  if (t_.source().begin.line > 0 && !path_.empty())
    return ctx_.file + ":" + std::to_string(t_.source().begin.line) + ":" + std::to_string(t_.source().begin.column) +
           ": ";
  return ctx_.file + ": ";
}

void TableReader::fail(const std::string& key, const std::string& message) const {
  throw SceneError(where(t_.get(key), key) + full(key) + ": " + message);
}

void TableReader::error(const std::string& key, const std::string& message) const {
  ctx_.note(SceneError(where(t_.get(key), key) + full(key) + ": " + message));
}

const toml::node* TableReader::get(const std::string& key) {
  read_.insert(key);
  return t_.get(key);
}

double TableReader::read_number(const toml::node& n, const std::string& key, Range range) const {
  if (!n.is_number()) throw SceneError(where(&n, key) + full(key) + ": expected a number, found " + type_name(n));
  double v = 0.0;
  if (const auto* i = n.as_integer()) {
    // A double holds integers exactly up to 2^53; past that, toml++ would
    // give no value (and a silent 0), so say so.
    const std::int64_t k = i->get();
    constexpr std::int64_t kExact = std::int64_t{1} << 53;
    if (k > kExact || k < -kExact)
      throw SceneError(where(&n, key) + full(key) + ": the integer " + std::to_string(k) +
                       " has no exact floating-point value (integers up to 2^53 = 9007199254740992 have); "
                       "write it with a decimal point or an exponent");
    v = static_cast<double>(k);
  } else {
    v = n.as_floating_point()->get();
  }
  if (std::isnan(v)) throw SceneError(where(&n, key) + full(key) + ": NaN is not a value");
  if (!std::isfinite(v)) throw SceneError(where(&n, key) + full(key) + ": must be finite, got " + num(v));
  if (!range.contains(v))
    throw SceneError(where(&n, key) + full(key) + ": must be " + range.violated_by(v) + ", got " + num(v));
  return v;
}

const SceneKey& TableReader::spec(const std::string& key, KeyType type) const {
  const SceneKey* k = find_scene_key(full(key));
  if (!k) throw std::logic_error("the scene loader reads " + full(key) + ", which scene/scene_keys.cpp does not list");
  if (k->type != type)
    throw std::logic_error("the scene loader reads " + full(key) + " as another type than scene/scene_keys.cpp says");
  return *k;
}

template <typename T>
static T default_of(const SceneKey& k) {
  if (const T* v = std::get_if<T>(&k.def)) return *v;
  throw std::logic_error(k.path + ": scene/scene_keys.cpp gives no default of this type; pass one");
}

// What a value that is wrong reads as: the key's default, where it has one
// of this type (an effect's depends on the scene, and has none).
template <typename T>
static T fallback_of(const SceneKey& k) {
  if (const T* v = std::get_if<T>(&k.def)) return *v;
  return T{};
}

void TableReader::check(const std::string& key) {
  const SceneKey* k = find_scene_key(full(key));
  if (!k || !has(key)) return;
  switch (k->type) {
    case KeyType::kNumber:
      number(key, 0.0);
      break;
    case KeyType::kInteger:
      integer(key);
      break;
    case KeyType::kBoolean:
      boolean(key);
      break;
    case KeyType::kChoice:
      choice(key);
      break;
    case KeyType::kText:
      text(key, "");
      break;
    case KeyType::kVec3:
      vec3(key, Eigen::Vector3d::Zero());
      break;
    case KeyType::kNumbers:
      numbers(key, {}, 0);
      break;
    case KeyType::kStrings:
      strings(key, {}, k->choices);
      break;
  }
}

double TableReader::number(const std::string& key) {
  const SceneKey& k = spec(key, KeyType::kNumber);
  const toml::node* n = get(key);
  return n ? recover([&] { return read_number(*n, key, k.range); }, fallback_of<double>(k)) : default_of<double>(k);
}

double TableReader::number(const std::string& key, double def) {
  const SceneKey& k = spec(key, KeyType::kNumber);
  const toml::node* n = get(key);
  return n ? recover([&] { return read_number(*n, key, k.range); }, def) : def;
}

int TableReader::integer(const std::string& key) {
  const SceneKey& k = spec(key, KeyType::kInteger);
  const toml::node* n = get(key);
  if (!n) return default_of<int>(k);
  return recover(
      [&] {
        if (!n->is_integer())
          throw SceneError(where(n, key) + full(key) + ": expected an integer, found " + type_name(*n));
        const std::int64_t v = n->value<std::int64_t>().value_or(0);
        if (v < k.lo || v > k.hi)
          throw SceneError(where(n, key) + full(key) + ": must be between " + std::to_string(k.lo) + " and " +
                           std::to_string(k.hi) + ", got " + std::to_string(v));
        return static_cast<int>(v);
      },
      fallback_of<int>(k));
}

bool TableReader::boolean(const std::string& key) {
  const SceneKey& k = spec(key, KeyType::kBoolean);
  const toml::node* n = get(key);
  if (!n) return default_of<bool>(k);
  if (!n->is_boolean()) {
    ctx_.note(SceneError(where(n, key) + full(key) + ": expected true or false, found " + type_name(*n)));
    return fallback_of<bool>(k);
  }
  return n->value<bool>().value_or(false);
}

std::string TableReader::choice(const std::string& key) {
  const SceneKey& k = spec(key, KeyType::kChoice);
  const toml::node* n = get(key);
  if (!n) return default_of<std::string>(k);
  return recover(
      [&] {
        if (!n->is_string())
          throw SceneError(where(n, key) + full(key) + ": expected a string, found " + type_name(*n));
        const std::string v = n->value<std::string>().value_or("");
        if (std::find(k.choices.begin(), k.choices.end(), v) == k.choices.end())
          throw SceneError(where(n, key) + full(key) + ": \"" + v + "\" is not one of " + one_of(k.choices));
        return v;
      },
      fallback_of<std::string>(k));
}

std::string TableReader::text(const std::string& key, const std::string& def) {
  spec(key, KeyType::kText);
  const toml::node* n = get(key);
  if (!n) return def;
  if (!n->is_string()) {
    ctx_.note(SceneError(where(n, key) + full(key) + ": expected a string, found " + type_name(*n)));
    return def;
  }
  return n->value<std::string>().value_or(def);
}

std::vector<double> TableReader::numbers(const std::string& key, const std::vector<double>& def, std::size_t n) {
  const SceneKey& k = spec(key, KeyType::kNumbers);
  // A required array that is wrong reads as zeros (the mistake noted).
  std::vector<double> fallback = def;
  if (n > 0) fallback.resize(n, 0.0);
  // n = 0: as many as the key's table entry allows.
  const std::size_t lo = n > 0 ? n : k.min_n, hi = n > 0 ? n : k.max_n;
  return recover([&] { return read_numbers(key, def, lo, hi, k.range); }, fallback);
}

std::vector<double> TableReader::read_numbers(const std::string& key, const std::vector<double>& def, std::size_t min_n,
                                              std::size_t max_n, Range range) {
  const toml::node* n = get(key);
  const std::string count = min_n == max_n       ? std::to_string(min_n)
                            : max_n == min_n + 1 ? std::to_string(min_n) + " or " + std::to_string(max_n)
                                                 : std::to_string(min_n) + " to " + std::to_string(max_n);
  // A default of the wrong length means the key has none: it is required.
  if (!n && def.size() < min_n) fail(key, "is needed: an array of " + count + " numbers");
  if (!n) return def;
  const toml::array* a = n->as_array();
  if (!a)
    throw SceneError(where(n, key) + full(key) + ": expected an array of " + count + " numbers, found " +
                     type_name(*n));
  if (a->size() < min_n || a->size() > max_n)
    throw SceneError(where(n, key) + full(key) + ": expected " + count + " numbers, found " +
                     std::to_string(a->size()));
  std::vector<double> out;
  for (std::size_t i = 0; i < a->size(); ++i) out.push_back(read_number(*a->get(i), key, range));
  return out;
}

Eigen::Vector3d TableReader::vec3(const std::string& key) {
  const SceneKey& k = spec(key, KeyType::kVec3);
  const Eigen::Vector3d def = default_of<Eigen::Vector3d>(k);
  return vec3(key, def);
}

Eigen::Vector3d TableReader::vec3(const std::string& key, const Eigen::Vector3d& def) {
  const SceneKey& k = spec(key, KeyType::kVec3);
  const std::vector<double> d{def.x(), def.y(), def.z()};
  const auto v = recover([&] { return read_numbers(key, d, 3, 3, k.range); }, d);
  return {v[0], v[1], v[2]};
}

std::vector<std::string> TableReader::strings(const std::string& key) {
  const SceneKey& k = spec(key, KeyType::kStrings);
  const auto def = default_of<std::vector<std::string>>(k);
  return recover([&] { return read_strings(key, def, k.choices); }, def);
}

std::vector<std::string> TableReader::strings(const std::string& key, const std::vector<std::string>& def,
                                              const std::vector<std::string>& allowed) {
  spec(key, KeyType::kStrings);
  return recover([&] { return read_strings(key, def, allowed); }, def);
}

std::vector<std::string> TableReader::read_strings(const std::string& key, const std::vector<std::string>& def,
                                                   const std::vector<std::string>& allowed) {
  const toml::node* n = get(key);
  if (!n) return def;
  const toml::array* a = n->as_array();
  if (!a) throw SceneError(where(n, key) + full(key) + ": expected an array of strings, found " + type_name(*n));
  std::vector<std::string> out;
  for (std::size_t i = 0; i < a->size(); ++i) {
    const toml::node* e = a->get(i);
    if (!e->is_string()) throw SceneError(where(e, key) + full(key) + ": expected strings, found " + type_name(*e));
    const std::string v = e->value<std::string>().value_or("");
    if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), v) == allowed.end())
      throw SceneError(where(e, key) + full(key) + ": \"" + v + "\" is not one of " + one_of(allowed));
    out.push_back(v);
  }
  return out;
}

std::optional<TableReader> TableReader::table(const std::string& key) {
  const toml::node* n = get(key);
  if (!n) return std::nullopt;
  if (!n->is_table()) {
    ctx_.note(SceneError(where(n, key) + full(key) + ": expected a table, found " + type_name(*n)));
    return std::nullopt;
  }
  return TableReader(*n->as_table(), full(key), ctx_);
}

std::vector<TableReader> TableReader::tables(const std::string& key) {
  std::vector<TableReader> out;
  const toml::node* n = get(key);
  if (!n) return out;
  const toml::array* a = n->as_array();
  if (!a) {
    ctx_.note(SceneError(where(n, key) + full(key) + ": expected an array of tables ([[" + full(key) + "]])"));
    return out;
  }
  for (std::size_t k = 0; k < a->size(); ++k) {
    const toml::node* e = a->get(k);
    if (!e->is_table()) {
      ctx_.note(SceneError(where(e, key) + full(key) + ": expected tables, found " + type_name(*e)));
      continue;
    }
    out.emplace_back(*e->as_table(), full(key) + "." + std::to_string(k), ctx_);
  }
  return out;
}

void TableReader::finish() const {
  for (auto&& [k, node] : t_) {
    const std::string key(k.str());
    if (read_.count(key)) continue;
    std::string msg = "unknown key \"" + key + "\"" + (path_.empty() ? "" : " in [" + path_ + "]");
    if (const std::string best = suggest_key(path_, key); !best.empty()) msg += "; did you mean \"" + best + "\"?";
    std::string loc;
    if (const std::string* o = ctx_.override_of(full(key)))
      loc = *o + ": ";
    else if (k.source().begin.line > 0)
      loc = ctx_.file + ":" + std::to_string(k.source().begin.line) + ":" + std::to_string(k.source().begin.column) +
            ": ";
    else
      loc = where(&node, key);
    ctx_.note(SceneError(loc + msg));
  }
}

}  // namespace swish
