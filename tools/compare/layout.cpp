#include "tools/compare/layout.hpp"

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>
#include <string>

#include "scene/scene_error.hpp"
#include "tools/compare/labels.hpp"

namespace swish::cli::compare {

std::pair<int, int> layout(std::vector<Result>& results) {
  // Every key any result sets, in order of first appearance; each result's
  // value for it (the last --set wins, "" if unset).
  std::vector<std::string> keys;
  std::vector<std::map<std::string, std::string>> values(results.size());
  for (std::size_t i = 0; i < results.size(); ++i)
    for (const auto& [k, v] : results[i].settings) {
      if (std::find(keys.begin(), keys.end(), k) == keys.end()) keys.push_back(k);
      values[i][k] = v;
    }
  std::vector<std::string> varied;
  for (const std::string& k : keys) {
    std::set<std::string> seen;
    for (auto& m : values) seen.insert(m[k]);
    if (seen.size() > 1) varied.push_back(k);
  }
  if (varied.empty()) {
    if (results.size() > 1) {
      for (std::size_t i = 0; i < results.size(); ++i) {
        results[i].label = results[i].run.label.empty() ? std::filesystem::path(results[i].dir).filename().string()
                                                        : results[i].run.label;
        results[i].row = 0;
        results[i].column = static_cast<int>(i);
      }
      return {1, static_cast<int>(results.size())};
    }
    if (!results.empty())
      results[0].label = results[0].run.label.empty() ? std::filesystem::path(results[0].dir).filename().string()
                                                      : results[0].run.label;
    return {1, 1};
  }
  auto text = [&](const std::string& k, const std::string& v) { return describe(k, v, label_parts(k, varied)); };

  std::vector<std::string> row_values, column_values;
  std::map<std::pair<int, int>, std::size_t> cell;
  for (std::size_t i = 0; i < results.size(); ++i) {
    std::string label, row = values[i][varied[0]], column;
    for (std::size_t k = 0; k < varied.size(); ++k) {
      const std::string& v = values[i][varied[k]];
      label += (k ? ", " : "") + text(varied[k], v);
      if (k > 0) column += (k > 1 ? "\n" : "") + v;
    }
    if (varied.size() == 1) std::swap(row, column);  // one setting: a single row
    auto index_of = [](std::vector<std::string>& list, const std::string& v) {
      auto it = std::find(list.begin(), list.end(), v);
      if (it == list.end()) it = list.insert(list.end(), v);
      return static_cast<int>(it - list.begin());
    };
    results[i].label = results[i].run.label.empty() ? label : results[i].run.label;
    results[i].row = index_of(row_values, row);
    results[i].column = index_of(column_values, column);
    const auto [it, fresh] = cell.emplace(std::pair{results[i].row, results[i].column}, i);
    if (!fresh)
      throw SceneError(results[it->second].dir + " and " + results[i].dir + ": the same settings (" + label +
                       "); give each variant once");
  }
  return {static_cast<int>(row_values.size()), static_cast<int>(column_values.size())};
}

}  // namespace swish::cli::compare
