#pragma once
// TOML scene files -> Model. Every value's unit is in its key (dt_s, mass_kg).

#include <string>
#include <vector>

#include "model.hpp"
#include "net_builder.hpp"
#include "scene_error.hpp"

namespace swish {

struct Scene {
  std::string path;          // the file it came from
  Model model;
  NetSpec net;               // what the net was built from
  double duration_s = 5.0;   // simulated time a run covers unless told otherwise
};

// Loads a scene, applying `overrides` ("key.path=value", as --set gives them)
// on top of the file before validating. Throws SceneError.
Scene load_scene(const std::string& path, const std::vector<std::string>& overrides = {});

// Loads from text (tests); `name` stands in for the file name in messages.
Scene load_scene_text(const std::string& text, const std::string& name,
                      const std::vector<std::string>& overrides = {});

}  // namespace swish
