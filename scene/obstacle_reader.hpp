#pragma once
// [[obstacles]]: static planes, boxes, spheres, capsules and meshes, each
// placed by its own keys, with its restitution, friction and colour.

#include <string>

#include "scene/scene_loader.hpp"
#include "scene/table_reader.hpp"

namespace swish {

// Reads every [[obstacles]] entry into scene.model.obstacles (and their
// colours into scene.view); warns of a ball or knot that starts inside one.
// `folder` is the scene file's (a mesh is relative to it).
void read_obstacles(TableReader& root, Scene& scene, const std::string& folder);

}  // namespace swish
