#include "tools/compare/results.hpp"

#include "tools/compare/labels.hpp"

namespace swish::cli::compare {

Result read_result(const std::string& dir) {
  Result r;
  r.dir = dir;
  r.run = frames::read_render_summary_in(dir);
  for (const std::string& s : r.run.set) r.settings.push_back(split_set(s));
  return r;
}

}  // namespace swish::cli::compare
