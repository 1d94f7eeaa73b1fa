#pragma once
// Coarser versions of a mesh for when it is drawn small: a thin bar's 24
// sides are 24 slivers that llvmpipe sets up and rasterizes in whole 4 x 4
// blocks, and a ball a few pixels across still costs its 2,208 triangles,
// twice a frame (the frame and the shadow map): at 320 x 180 the frame's
// bars were a tenth of a frame's drawing. Each level is an index list into
// the mesh's own vertices (meshoptimizer's edge-collapse simplifier, which
// keeps texture seams and creases) with how far it strays from the mesh
// along each of the mesh's axes, so that a frame draws, per mesh, the
// coarsest level whose deviation, scaled as the mesh is drawn, stays under
// a quarter of a pixel (4x MSAA's coverage step at an edge).

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "render/mesh.hpp"

namespace swish::render {

struct MeshLevel {
  std::vector<std::uint32_t> index;  // triangles, into the mesh's vertices
  // How far the level strays from the mesh along each of its axes, in its
  // units (mesh_lod.cpp says how it is found): along x and z alone for a
  // bar whose rings lost corners, so that a bar drawn long and thin (scaled
  // by its length along y) is judged by its radius.
  Eigen::Vector3f error = Eigen::Vector3f::Zero();
};

// The mesh itself (error 0), then levels of about half the triangles of
// the one before, while a level still takes off a quarter and keeps more
// than `min_triangles`.
std::vector<MeshLevel> mesh_levels(const Mesh& mesh, std::size_t min_triangles = 8);

// The coarsest of the levels' `errors` (the first the mesh's own, 0) whose
// deviation, with the mesh's axes scaled by `axis_scale` as it is drawn,
// stays within `tolerance` of `pixel` (a pixel's or a shadow texel's size
// in the world where the mesh is).
std::size_t pick_level(const std::vector<Eigen::Vector3f>& errors, const Eigen::Vector3f& axis_scale, float pixel,
                       float tolerance = 0.25f);

}  // namespace swish::render
