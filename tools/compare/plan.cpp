#include "tools/compare/plan.hpp"

#include <algorithm>
#include <cstdio>
#include <map>
#include <sstream>

#include "scene/scene_error.hpp"
#include "tools/compare/labels.hpp"

namespace swish::cli::compare {

namespace {

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t"), b = s.find_last_not_of(" \t");
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

}  // namespace

Vary parse_vary(const std::string& spec) {
  const std::string where = "--vary " + spec;
  const auto eq = spec.find('=');
  if (eq == std::string::npos || trim(spec.substr(0, eq)).empty())
    throw SceneError(where + ": expected key.path=value1,value2,...");
  Vary v;
  v.key = trim(spec.substr(0, eq));
  // Values split at commas outside brackets, so that arrays ([8, 6, 8]) can vary too.
  std::string current;
  int depth = 0;
  const std::string list = spec.substr(eq + 1);
  if (trim(list).empty()) throw SceneError(where + ": no values to vary over (expected key.path=value1,value2,...)");
  for (std::size_t k = 0; k <= list.size(); ++k) {
    const char c = k < list.size() ? list[k] : ',';
    if (c == '[') ++depth;
    if (c == ']') --depth;
    if (c == ',' && depth <= 0) {
      const std::string value = trim(current);
      if (value.empty()) throw SceneError(where + ": an empty value in the list");
      if (std::find(v.values.begin(), v.values.end(), value) != v.values.end())
        throw SceneError(where + ": the value " + value + " is given twice");
      v.values.push_back(value);
      current.clear();
    } else {
      current += c;
    }
  }
  return v;
}

std::vector<Variant> variants(const std::vector<std::string>& base_set, const std::vector<Vary>& varies) {
  std::vector<std::string> keys;
  for (const Vary& v : varies) keys.push_back(v.key);
  std::vector<Variant> out(1, Variant{base_set, "", ""});
  for (const Vary& v : varies) {
    std::vector<Variant> next;
    for (const Variant& done : out)
      for (const std::string& value : v.values) {
        Variant x = done;
        x.set.push_back(v.key + "=" + value);
        const int parts = label_parts(v.key, keys);
        x.label += (x.label.empty() ? "" : ", ") + describe(v.key, value, parts);
        x.name += "_" + folder_part(short_name(v.key, parts)) + "_" + folder_part(unquote(value));
        next.push_back(x);
      }
    out = std::move(next);
  }
  for (std::size_t k = 0; k < out.size(); ++k) {
    char index[24];
    std::snprintf(index, sizeof index, "%02zu", k);
    out[k].name = index + out[k].name;
  }
  return out;
}

std::vector<std::string> render_command(const RenderSpec& spec, const Variant& v, const std::string& dir) {
  std::vector<std::string> a = {spec.swish, "render", spec.scene};
  for (const std::string& s : v.set) {
    a.push_back("--set");
    a.push_back(s);
  }
  if (!spec.memory_budget.empty()) a.insert(a.end(), {"--memory-budget", spec.memory_budget});
  if (spec.seconds >= 0) {
    std::ostringstream s;
    s << spec.seconds;
    a.insert(a.end(), {"--seconds", s.str()});
  }
  a.insert(a.end(),
           {"--fps", std::to_string(spec.fps), "--size", spec.size, "--samples", std::to_string(spec.samples), "--gl",
            spec.gl, "-q", "--force", "--label", v.label, "-o", dir, "--summary", dir + "/summary.json"});
  return a;
}

std::string shell_line(const std::vector<std::string>& argv) {
  std::string line;
  for (const std::string& a : argv) {
    if (!line.empty()) line += ' ';
    const bool plain = !a.empty() && a.find_first_not_of(
                                         "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                         "0123456789_-./=:,+@%") == std::string::npos;
    if (plain) {
      line += a;
      continue;
    }
    line += '\'';
    for (const char c : a) line += c == '\'' ? std::string("'\\''") : std::string(1, c);
    line += '\'';
  }
  return line;
}

}  // namespace swish::cli::compare
