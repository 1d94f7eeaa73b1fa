#include "scene/overrides.hpp"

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
    for (std::size_t k = 0; k + 1 < parts.size(); ++k) {
      toml::node* n = t->get(parts[k]);
      if (!n) {
        t->insert(parts[k], toml::table{});
        n = t->get(parts[k]);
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
