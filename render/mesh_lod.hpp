#pragma once
// Coarser versions of a mesh for when it is drawn small: a ball a few pixels
// across costs its 2,208 triangles' set-up twice a frame (the frame and the
// shadow map) whatever it covers, and at 320 x 180 that was a fifth of a
// frame's drawing. Each level is an index list into the mesh's own vertices
// (meshoptimizer's edge-collapse simplifier keeps the texture seams) with its
// largest deviation from the mesh, so that a frame draws the coarsest level
// whose deviation stays under a fraction of its pixel.

#include <cstdint>
#include <vector>

#include "render/mesh.hpp"

namespace swish::render {

struct MeshLevel {
  std::vector<std::uint32_t> index;  // triangles, into the mesh's vertices
  float error = 0.0f;                // largest deviation from the mesh, in the mesh's units
};

// The mesh itself (error 0), then levels of about a quarter of the
// triangles each, while a level still halves the count and keeps more
// than `min_triangles`.
std::vector<MeshLevel> mesh_levels(const Mesh& mesh, std::size_t min_triangles = 32);

// The coarsest of `errors` (ascending, the first 0) whose deviation, scaled
// by `scale` (the drawn size over the mesh's), stays within `tolerance` of
// the world's length `pixel` (a pixel or a shadow texel where the mesh is).
std::size_t pick_level(const std::vector<float>& errors, float scale, float pixel, float tolerance = 0.2f);

}  // namespace swish::render
