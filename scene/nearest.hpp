#pragma once
// The nearest known name to a misspelt one, for "did you mean" (scene keys,
// subcommands, options).

#include <string>
#include <vector>

namespace swish {

// Levenshtein distance: insertions, deletions and substitutions.
std::size_t edit_distance(const std::string& a, const std::string& b);

// The nearest of `known` to `word`, or "" when none is within a third of
// the word's length (at least 2 edits). A known name's stems before each
// '_' count as it ("stifness" finds "stiffness_n_m").
std::string nearest(const std::string& word, const std::vector<std::string>& known);

}  // namespace swish
