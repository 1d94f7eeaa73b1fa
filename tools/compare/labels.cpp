#include "tools/compare/labels.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <sstream>
#include <vector>

#include "engine/model.hpp"
#include "scene/scene_keys.hpp"

namespace swish::cli::compare {

std::string short_name(const std::string& key, int parts) {
  std::vector<std::string> p;
  std::stringstream ss(key);
  for (std::string x; std::getline(ss, x, '.');) p.push_back(x);
  std::string last = p.empty() ? key : p.back();
  for (const char* unit : {"_n_s_m3", "_n_s_m", "_n_m", "_m_s2", "_m_s", "_rad_s", "_kg", "_deg", "_s", "_m", "_j"}) {
    const std::string u(unit);
    if (last.size() > u.size() && last.compare(last.size() - u.size(), u.size(), u) == 0) {
      last.resize(last.size() - u.size());
      break;
    }
  }
  std::string name = last;
  if (parts >= 2 && p.size() >= 2) {
    const std::string& owner = p[p.size() - 2];
    const bool index = std::all_of(owner.begin(), owner.end(), [](char c) { return c >= '0' && c <= '9'; });
    if (index && p.size() >= 3) {
      // throws.0.velocity_m_s: "throw 0 velocity".
      std::string array = p[p.size() - 3];
      if (array.size() > 1 && array.back() == 's') array.pop_back();
      name = array + " " + owner + " " + name;
    } else {
      name = owner + " " + name;
    }
  }
  std::replace(name.begin(), name.end(), '_', ' ');
  return name;
}

int label_parts(const std::string& key, const std::vector<std::string>& varied) {
  const std::string name = short_name(key);
  int same = 0;
  for (const std::string& k : varied) same += short_name(k) == name ? 1 : 0;
  if (same > 1) return 2;
  // A name the scene file has in more than one section ("stiffness_n_m",
  // "restitution") or in an array's entries reads with its owner.
  const SceneKey* k = find_scene_key(key);
  if (!k) return 1;
  if (k->section().find("[]") != std::string::npos) return 2;
  for (const SceneKey& other : scene_keys())
    if (other.name() == k->name() && other.path != k->path) return 2;
  return 1;
}

std::string unquote(const std::string& v) {
  if (v.size() >= 2 && (v.front() == '"' || v.front() == '\'') && v.back() == v.front())
    return v.substr(1, v.size() - 2);
  return v;
}

std::string describe(const std::string& key, const std::string& value, int parts) {
  const std::string v = unquote(value);
  if (short_name(key) == "integrator")
    for (int i = 0; i < kIntegratorCount; ++i)
      if (v == integrator_name(static_cast<Integrator>(i))) return integrator_label(static_cast<Integrator>(i));
  if (v == "true") return short_name(key, parts) + " on";
  if (v == "false") return short_name(key, parts) + " off";
  // With the key's unit ("stiffness 2500 N/m"); colours and pure numbers have none.
  const SceneKey* k = find_scene_key(key);
  const bool unit = k && !k->unit.empty() && k->unit.find("RGB") == std::string::npos;
  return short_name(key, parts) + " " + v + (unit ? " " + k->unit : "");
}

std::string folder_part(const std::string& s) {
  std::string out;
  for (const char c : s) out += std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' ? c : '_';
  return out;
}

std::pair<std::string, std::string> split_set(const std::string& s) {
  const auto eq = s.find('=');
  return {s.substr(0, eq), eq == std::string::npos ? "" : s.substr(eq + 1)};
}

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::string cost_text(double ms_per_s) {
  return (ms_per_s >= 100 ? fixed(ms_per_s, 0) : fixed(ms_per_s, 1)) + " ms per simulated s";
}

}  // namespace swish::cli::compare
