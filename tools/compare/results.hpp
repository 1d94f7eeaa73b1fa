#pragma once
// What each variant's run came to, read back from the summary.json that
// `swish render --summary` wrote into its folder.

#include <string>
#include <utility>
#include <vector>

#include "tools/frame_loop/render_summary.hpp"

namespace swish::cli::compare {

// A variant's outcome, read back from its folder's summary.json.
struct Result {
  std::string dir;
  frames::RenderSummary run;                                  // its label is swish render's --label
  std::vector<std::pair<std::string, std::string>> settings;  // key -> value, from run.set
  // Set by layout():
  std::string label;
  int row = 0, column = 0;
};
// Throws SceneError naming the folder when it has no readable summary.
Result read_result(const std::string& dir);

}  // namespace swish::cli::compare
