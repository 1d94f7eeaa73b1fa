#include "tools/compare/labels.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <sstream>
#include <vector>

#include "engine/model.hpp"

namespace swish::cli::compare {

std::string short_name(const std::string& key, int parts) {
  std::vector<std::string> p;
  std::stringstream ss(key);
  for (std::string x; std::getline(ss, x, '.');) p.push_back(x);
  std::string last = p.empty() ? key : p.back();
  for (const char* unit : {"_n_s_m", "_n_m", "_m_s2", "_m_s", "_kg", "_deg", "_s", "_m"}) {
    const std::string u(unit);
    if (last.size() > u.size() && last.compare(last.size() - u.size(), u.size(), u) == 0) {
      last.resize(last.size() - u.size());
      break;
    }
  }
  std::string name = last;
  for (int k = 2; k <= parts && static_cast<int>(p.size()) >= k; ++k) name = p[p.size() - k] + " " + name;
  std::replace(name.begin(), name.end(), '_', ' ');
  return name;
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
  return short_name(key, parts) + " " + v;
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
