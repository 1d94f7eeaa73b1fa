// The scene layer's one file that includes assimp.

#include "scene/net_mesh_file.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include "engine/limits.hpp"
#include "io/text_io.hpp"

namespace swish {

namespace {

// Reading a mesh takes some times its file's size (assimp's measured peak
// on OBJ and PLY nets was 6-12 times); refused beyond the budget.
constexpr double kReadBytesPerFileByte = 16.0;

struct Reader {
  const aiScene* scene;
  std::vector<Eigen::Vector3d> points;
  std::vector<std::array<std::int32_t, 4>> faces;
  std::size_t lines = 0;

  void node(const aiNode* n, const aiMatrix4x4& parent) {
    const aiMatrix4x4 to_world = parent * n->mTransformation;
    for (unsigned i = 0; i < n->mNumMeshes; ++i) mesh(scene->mMeshes[n->mMeshes[i]], to_world, n->mMeshes[i]);
    for (unsigned c = 0; c < n->mNumChildren; ++c) node(n->mChildren[c], to_world);
  }
  void mesh(const aiMesh* m, const aiMatrix4x4& to_world, unsigned index) {
    const auto base = static_cast<std::int64_t>(points.size());
    for (unsigned v = 0; v < m->mNumVertices; ++v) {
      const aiVector3D p = to_world * m->mVertices[v];
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
        throw std::runtime_error("vertex " + std::to_string(v) + " of mesh " + std::to_string(index) +
                                 " is not a finite number");
      points.emplace_back(p.x, p.y, p.z);
    }
    if (points.size() > 0x7fffffffu) throw std::runtime_error("more vertices than a 32-bit index holds");
    for (unsigned f = 0; f < m->mNumFaces; ++f) {
      const aiFace& face = m->mFaces[f];
      if (face.mNumIndices < 3) {
        ++lines;  // points and lines: no part of a net's surface
        continue;
      }
      if (face.mNumIndices > 4)
        throw std::runtime_error("face " + std::to_string(f) + " of mesh " + std::to_string(index) + " has " +
                                 std::to_string(face.mNumIndices) +
                                 " corners: a net is made of triangles and quads (triangulate or quadrangulate "
                                 "it in the modeller)");
      std::array<std::int32_t, 4> c{-1, -1, -1, -1};
      for (unsigned k = 0; k < face.mNumIndices; ++k) {
        if (face.mIndices[k] >= m->mNumVertices)
          throw std::runtime_error("face " + std::to_string(f) + " of mesh " + std::to_string(index) +
                                   " names vertex " + std::to_string(face.mIndices[k]) + " of " +
                                   std::to_string(m->mNumVertices));
        c[k] = static_cast<std::int32_t>(base + face.mIndices[k]);
      }
      faces.push_back(c);
    }
  }
};

}  // namespace

NetMesh read_net_mesh(const std::string& path, std::uint64_t budget_bytes) {
  if (const std::string problem = io::file_problem(path); !problem.empty()) throw std::runtime_error(problem);
  const double need = kReadBytesPerFileByte * static_cast<double>(std::filesystem::file_size(path));
  if (need > static_cast<double>(budget_bytes))
    throw std::runtime_error("reading this mesh needs about " + bytes_text(need) + ", beyond the memory budget of " +
                             bytes_text(static_cast<double>(budget_bytes)) +
                             " (set with --memory-budget or SWISH_MEMORY_BUDGET)");
  Assimp::Importer importer;
  // No triangulation (quads stay quads: their diagonals are the shear
  // springs) and no joining: welding is the net's, with its tolerance.
  // (Not aiProcess_ValidateDataStructure either: it refuses a mesh without
  // faces before this can say so; the indices are checked here and in
  // weld_mesh.)
  const aiScene* scene = importer.ReadFile(path, 0);
  if (!scene || !scene->mRootNode)
    throw std::runtime_error(std::string("not a mesh swish can read (") + importer.GetErrorString() + ")");
  Reader r{scene, {}, {}, 0};
  r.node(scene->mRootNode, aiMatrix4x4());
  if (r.faces.empty() && r.points.empty() && r.lines == 0)
    throw std::runtime_error("holds no mesh: no vertices and no faces (is it a mesh file?)");
  if (r.faces.empty())
    throw std::runtime_error(r.lines ? "the mesh has only points and lines, no faces: a net needs triangles or quads"
                                     : "the mesh has no faces: a net needs triangles or quads");
  NetMesh out;
  out.x.resize(3, static_cast<Eigen::Index>(r.points.size()));
  for (std::size_t k = 0; k < r.points.size(); ++k) out.x.col(static_cast<Eigen::Index>(k)) = r.points[k];
  out.faces = std::move(r.faces);
  return out;
}

}  // namespace swish
