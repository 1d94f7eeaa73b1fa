#pragma once
// The [net] and [frame] tables: the net's shape (box, flat, cylinder, disc or
// a mesh file), springs, ties, pins by set and by selector, built into the
// scene's Model once its size fits the memory budget.

#include <string>

#include "scene/scene_loader.hpp"
#include "scene/table_reader.hpp"

namespace swish {

// `folder` is the scene file's (net.mesh is relative to it).
void read_net(TableReader& root, Scene& scene, const std::string& folder);

}  // namespace swish
