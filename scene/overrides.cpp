#include "scene/overrides.hpp"

#include <algorithm>

#include "scene/scene_error.hpp"
#include "scene/toml_guard.hpp"

namespace swish {

namespace {

std::vector<std::string> split_path(const std::string& key, const std::string& where) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = key.find('.', start);
    parts.push_back(key.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (parts.back().empty()) throw SceneError(where + ": empty part in key path \"" + key + "\"");
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return parts;
}

bool is_index(const std::string& part) {
  return !part.empty() && part.size() < 7 &&
         std::all_of(part.begin(), part.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// Entry parts[k + 1] of the array of tables at parts[k] ("throws.0.time_s"):
// an existing entry, or a new one just past the last.
toml::table* array_entry(toml::array& a, const std::vector<std::string>& parts, std::size_t k, const std::string& where,
                         bool& added) {
  const std::string& name = parts[k];
  if (k + 2 >= parts.size() || !is_index(parts[k + 1]))
    throw SceneError(where + ": \"" + name + "\" is an array of tables ([[" + name +
                     "]]); set a key of one entry, as " + name + ".0." +
                     (is_index(parts.back()) ? std::string("KEY") : parts.back()));
  const std::size_t i = std::stoul(parts[k + 1]);
  if (i > a.size())
    throw SceneError(where + ": " + name + " has " + std::to_string(a.size()) + " entr" +
                     (a.size() == 1 ? "y" : "ies") +
                     (a.empty()       ? ""
                      : a.size() == 1 ? " (" + name + ".0)"
                                      : " (" + name + ".0 to " + name + "." + std::to_string(a.size() - 1) + ")") +
                     "; " + name + "." + std::to_string(a.size()) + " adds one");
  added = i == a.size();
  if (added) a.push_back(toml::table{});
  toml::node* e = a.get(i);
  if (!e->is_table()) throw SceneError(where + ": " + name + "." + parts[k + 1] + " is a value, not a table");
  return e->as_table();
}

// The value as TOML ("0.002", "[1, 2, 3]", "true", "\"rk4\""), else as a bare
// string ("rk4"); held as key "v" of the returned table.
toml::table parse_value(const std::string& text) {
  const std::string doc = "v = " + text;
  // Text toml++ cannot be trusted with (see toml_guard.hpp) is a bare string.
  if (!toml_guard(doc)) try {
      toml::table t = toml::parse(doc);
      if (t.contains("v") && t.size() == 1) return t;
    } catch (const toml::parse_error&) {
    }
  toml::table t;
  t.insert("v", text);
  return t;
}

}  // namespace

std::map<std::string, std::string> apply_overrides(toml::table& root, const std::vector<std::string>& overrides) {
  std::map<std::string, std::string> origin;
  for (const std::string& o : overrides) {
    const std::string where = "--set " + o;
    const std::size_t eq = o.find('=');
    if (eq == std::string::npos || eq == 0) throw SceneError(where + ": expected key.path=value");
    const std::string key = o.substr(0, eq);
    const std::vector<std::string> parts = split_path(key, where);
    toml::table* t = &root;
    // A table, array or entry this --set makes is its doing: what is wrong
    // inside it (an unknown key, a missing one) is blamed on the --set, not
    // on the file, where no line holds it.
    std::string path;
    auto made = [&](const std::string& p) { origin.emplace(p, where); };
    for (std::size_t k = 0; k + 1 < parts.size(); ++k) {
      toml::node* n = t->get(parts[k]);
      const bool indexed = k + 2 < parts.size() && is_index(parts[k + 1]);
      path += (path.empty() ? "" : ".") + parts[k];
      if (!n) {
        if (indexed)
          t->insert(parts[k], toml::array{});
        else
          t->insert(parts[k], toml::table{});
        n = t->get(parts[k]);
        made(path);
      }
      if (n->is_array()) {
        bool added = false;
        t = array_entry(*n->as_array(), parts, k, where, added);
        ++k;  // past the index
        path += "." + parts[k];
        if (added) made(path);
        continue;
      }
      if (!n->is_table())
        throw SceneError(where + ": \"" + parts[k] + "\" is a value, not a table, so it has no key \"" + parts[k + 1] +
                         "\"");
      t = n->as_table();
    }
    const toml::table value = parse_value(o.substr(eq + 1));
    // A table given whole would silently put defaults in place of every key
    // it leaves out: --set sets keys, one at a time.
    if (const toml::node* old = t->get(parts.back()); old && old->is_table() && value.get("v")->is_table())
      throw SceneError(where + ": would replace the whole [" + key + "] table; set its keys one at a time (--set " +
                       key + ".KEY=VALUE)");
    value.get("v")->visit([&](auto&& v) { t->insert_or_assign(parts.back(), v); });
    origin[key] = where;
  }
  return origin;
}

}  // namespace swish
