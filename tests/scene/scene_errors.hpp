#pragma once
// What loading a scene's text says is wrong, for the loader's tests.

#include <string>
#include <vector>

#include "scene/scene_loader.hpp"

namespace swish::test {

// The SceneError the text (with `overrides`, as --set gives them) raises,
// every line of it, or "(no error)"; `name` is the file it is said to be.
inline std::string error_of(const std::string& text, const std::vector<std::string>& overrides = {},
                            const std::string& name = "scene.toml") {
  try {
    load_scene_text(text, name, overrides);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace swish::test
