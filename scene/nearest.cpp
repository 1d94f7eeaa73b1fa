#include "scene/nearest.hpp"

#include <algorithm>

namespace swish {

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

namespace {

// A misspelt word is measured against a known name and its stems before
// each '_' ("stiffness_n_m": also "stiffness", "stiffness_n"), so that a key
// written without its unit finds it.
std::size_t name_distance(const std::string& word, const std::string& name) {
  std::size_t best = edit_distance(word, name);
  for (std::size_t u = name.find('_'); u != std::string::npos; u = name.find('_', u + 1))
    best = std::min(best, edit_distance(word, name.substr(0, u)));
  return best;
}

}  // namespace

std::string nearest(const std::string& word, const std::vector<std::string>& known) {
  std::string best;
  std::size_t best_d = std::max<std::size_t>(2, word.size() / 3) + 1;
  for (const std::string& k : known)
    if (const std::size_t d = name_distance(word, k); d < best_d) {
      best_d = d;
      best = k;
    }
  return best;
}

}  // namespace swish
