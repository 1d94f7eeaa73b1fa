#pragma once
// A net's mesh from a file, through assimp: every mesh the file holds, its
// nodes' transforms applied, triangles and quads as they are (not
// triangulated), in single precision as assimp reads them.

#include <cstdint>
#include <string>

#include "engine/net_mesh.hpp"

namespace swish {

// What a file holds as a net, before welding. `budget_bytes` bounds the
// file's size (reading needs some times it) and the faces'. Throws
// std::runtime_error saying what is wrong: not a mesh, no faces, a face of
// more than four corners, a vertex that is not a finite number, too big.
NetMesh read_net_mesh(const std::string& path, std::uint64_t budget_bytes);

}  // namespace swish
