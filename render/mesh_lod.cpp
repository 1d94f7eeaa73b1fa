#include "render/mesh_lod.hpp"

#include <meshoptimizer.h>

namespace swish::render {

std::vector<MeshLevel> mesh_levels(const Mesh& mesh, std::size_t min_triangles) {
  std::vector<MeshLevel> levels{{mesh.index, 0.0f}};
  if (mesh.index.empty()) return levels;
  const float* pos = mesh.position.data();
  const std::size_t n = mesh.vertices();
  // meshoptimizer's errors are relative to this length.
  const float scale = meshopt_simplifyScale(pos, n, 3 * sizeof(float));
  std::vector<std::uint32_t> out(mesh.index.size());
  for (;;) {
    const std::size_t have = levels.back().index.size();
    const std::size_t target = have / 4 / 3 * 3;
    if (target / 3 < min_triangles) break;
    float relative = 0.0f;
    // From the mesh itself each time (not the level before), so that errors
    // do not add up, and no further than 5% of the mesh's size: past that,
    // a textured mesh's seams (which the simplifier keeps) force collapses
    // that no longer keep the shape (the shipped ball's third level was 236
    // triangles a radius off). The open edges (a cylinder's ends) stay where
    // they are.
    const std::size_t got = meshopt_simplify(out.data(), mesh.index.data(), mesh.index.size(), pos, n,
                                             3 * sizeof(float), target, 0.05f, meshopt_SimplifyLockBorder, &relative);
    if (got == 0 || got > have / 2) break;
    levels.push_back(
        {std::vector<std::uint32_t>(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(got)), relative * scale});
  }
  return levels;
}

std::size_t pick_level(const std::vector<float>& errors, float scale, float pixel, float tolerance) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < errors.size(); ++i)
    if (errors[i] * scale <= tolerance * pixel) best = i;
  return best;
}

}  // namespace swish::render
