// The only file that includes assimp.

#include "render/asset_import.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <stdexcept>

#include "io/text_io.hpp"

namespace swish::render {

Mesh load_mesh(const std::string& path) {
  if (const std::string problem = io::file_problem(path); !problem.empty())
    throw std::runtime_error(path + ": " + problem);
  Assimp::Importer importer;
  const aiScene* scene =
      importer.ReadFile(path, aiProcess_Triangulate | aiProcess_GenSmoothNormals | aiProcess_JoinIdenticalVertices);
  if (!scene || !scene->mNumMeshes)
    throw std::runtime_error(path + ": not a readable mesh (" + importer.GetErrorString() + ")");
  Mesh out;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    const auto base = static_cast<std::uint32_t>(out.vertices());
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D& p = mesh->mVertices[v];
      const aiVector3D n = mesh->HasNormals() ? mesh->mNormals[v] : aiVector3D(0, 1, 0);
      const aiVector3D t = mesh->HasTextureCoords(0) ? mesh->mTextureCoords[0][v] : aiVector3D(0, 0, 0);
      out.position.insert(out.position.end(), {p.x, p.y, p.z});
      out.normal.insert(out.normal.end(), {n.x, n.y, n.z});
      out.uv.insert(out.uv.end(), {t.x, t.y});
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;
      for (int k = 0; k < 3; ++k) out.index.push_back(base + face.mIndices[k]);
    }
  }
  if (out.index.empty()) throw std::runtime_error(path + ": the mesh has no triangles");
  return out;
}

}  // namespace swish::render
