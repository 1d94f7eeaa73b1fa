#pragma once
// Where each variant's tile goes and what it says: rows and columns by the
// settings that differ between the variants.

#include <utility>
#include <vector>

#include "tools/compare/results.hpp"

namespace swish::cli::compare {

// Places each result by the settings that differ between them: rows for
// the first setting that varies, columns for the rest; and labels it with
// its given label or else by those settings ("damper 150", "RK4, dt
// 0.004"). Returns {rows, columns}.
std::pair<int, int> layout(std::vector<Result>& results);

}  // namespace swish::cli::compare
