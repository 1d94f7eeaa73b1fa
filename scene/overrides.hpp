#pragma once
// --set key.path=value on a parsed TOML document.

#include <toml++/toml.h>

#include <map>
#include <string>
#include <vector>

namespace swish {

// Applies each "a.b.c=value" to root (value read as TOML, else as a bare
// string) and returns, for each key path set, the text that set it.
// Throws SceneError on malformed text.
std::map<std::string, std::string> apply_overrides(toml::table& root, const std::vector<std::string>& overrides);

}  // namespace swish
