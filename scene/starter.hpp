#pragma once
// Starter scenes (`swish new`), made from the key table: every section and
// key, the ones the starter sets as values and the rest commented out at
// their defaults, each with its unit and meaning. Each starter runs as it is
// and shows a ball going into its net.

#include <string>
#include <vector>

namespace swish {

// "box", "goal", "flat", "hammock".
const std::vector<std::string>& starter_nets();

// The starter for `net`; with `defaults_written`, the defaults are values
// too, not comments (a test loads both and finds the same scene). Throws
// std::invalid_argument naming the nets when `net` is none of them.
std::string starter_scene(const std::string& net, bool defaults_written = false);

}  // namespace swish
