#pragma once
// Meshes from files, through assimp.

#include <string>

#include "render/mesh.hpp"

namespace swish::render {

// All meshes of the file merged into one, triangulated, with normals and
// texture coordinates (zero where the file has none). Throws
// std::runtime_error naming the file on failure.
Mesh load_mesh(const std::string& path);

}  // namespace swish::render
