#include "render/mesh_lod.hpp"

#include <meshoptimizer.h>

#include <algorithm>
#include <cmath>
#include <utility>

namespace swish::render {

namespace {

Eigen::Vector3f at(const std::vector<float>& v, std::uint32_t i) { return {v[3 * i], v[3 * i + 1], v[3 * i + 2]}; }

// How far a level's triangles lie off the surface their corners are on,
// along each axis. From the corners' normals: an edge of length L whose
// ends' normals differ by dn spans an arc of radius R = L^2 / (L . dn),
// whose chord lies R (1 - cos(half its angle)) inside; a triangle's middle
// lies up to 4/3 of its edges' depth inside (a sphere's), along its
// corners' normals. Where the simplifier's own error (a quadric's, along
// no axis in particular) is the larger, as where flat-shaded faces meet at
// creases the normals say nothing about, it counts along every axis. Its
// quadric put the shipped bar's 8-sided level at half its real depth.
Eigen::Vector3f deviation(const Mesh& mesh, const std::vector<std::uint32_t>& index, float quadric) {
  Eigen::Vector3f along = Eigen::Vector3f::Zero();
  float deepest = 0.0f;
  const bool normals = mesh.normal.size() == mesh.position.size();
  for (std::size_t t = 0; normals && t + 2 < index.size(); t += 3) {
    float edge = 0.0f;
    Eigen::Vector3f reach = Eigen::Vector3f::Zero();  // the corners' normals' largest share of each axis
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t a = index[t + e], b = index[t + (e + 1) % 3];
      const Eigen::Vector3f na = at(mesh.normal, a).normalized(), nb = at(mesh.normal, b).normalized();
      reach = reach.cwiseMax(na.cwiseAbs());
      const Eigen::Vector3f d = at(mesh.position, b) - at(mesh.position, a);
      const float bend = d.dot(nb - na);
      if (bend <= 0.0f) continue;  // flat, or hollow: the chord lies on or outside
      const float r = d.squaredNorm() / bend, half = std::min(1.0f, d.norm() / (2.0f * r));
      edge = std::max(edge, r * (1.0f - std::sqrt(1.0f - half * half)));
    }
    along = along.cwiseMax(edge * 4.0f / 3.0f * reach);
    deepest = std::max(deepest, edge * 4.0f / 3.0f);
  }
  return quadric > deepest ? Eigen::Vector3f::Constant(quadric) : along;
}

}  // namespace

std::vector<MeshLevel> mesh_levels(const Mesh& mesh, std::size_t min_triangles) {
  std::vector<MeshLevel> levels{{mesh.index, Eigen::Vector3f::Zero()}};
  if (mesh.index.empty()) return levels;
  const float* pos = mesh.position.data();
  const std::size_t n = mesh.vertices();
  // meshoptimizer's errors are relative to this length.
  const float scale = meshopt_simplifyScale(pos, n, 3 * sizeof(float));
  std::vector<std::uint32_t> out(mesh.index.size());
  for (;;) {
    const std::size_t have = levels.back().index.size();
    const std::size_t target = have / 2 / 3 * 3;
    if (target / 3 < min_triangles) break;
    float relative = 0.0f;
    // From the mesh itself each time (not the level before), so that errors
    // do not add up, and no further than 2% of the mesh's size: past that,
    // a textured mesh's seams (which the simplifier keeps) force collapses
    // that no longer keep the shape (the shipped ball's 316-triangle level
    // at 5% folded on itself; at no limit, its 236-triangle level was a
    // radius off). Open edges stay where they are.
    const std::size_t got = meshopt_simplify(out.data(), mesh.index.data(), mesh.index.size(), pos, n,
                                             3 * sizeof(float), target, 0.02f, meshopt_SimplifyLockBorder, &relative);
    if (got == 0 || got > have * 3 / 4) break;
    std::vector<std::uint32_t> index(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(got));
    const Eigen::Vector3f error = deviation(mesh, index, relative * scale);
    levels.push_back({std::move(index), error});
  }
  return levels;
}

std::size_t pick_level(const std::vector<Eigen::Vector3f>& errors, const Eigen::Vector3f& axis_scale, float pixel,
                       float tolerance) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < errors.size(); ++i)
    if (errors[i].cwiseProduct(axis_scale).norm() <= tolerance * pixel) best = i;
  return best;
}

}  // namespace swish::render
