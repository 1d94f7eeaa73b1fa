#pragma once
// What the renderer keeps on the GPU: meshes, textures and the framebuffers
// a frame is drawn through, each built here and owned by RAII handles.

#include <Eigen/Core>
#include <array>
#include <vector>

#include "io/image.hpp"
#include "render/gl_objects.hpp"
#include "render/mesh.hpp"

namespace swish::render {

// A mesh's vertex array: positions, normals, uv (attributes 0, 1, 2) and
// the index buffer, which holds the mesh's coarser levels
// (render/mesh_lod.hpp) one after another.
struct GpuMesh {
  GlObject vao;
  std::array<GlObject, 4> buffers;
  struct Level {
    GLsizei first = 0, count = 0;  // indices
  };
  std::vector<Level> levels;            // the mesh itself first
  std::vector<Eigen::Vector3f> errors;  // each level's deviation along the mesh's axes (MeshLevel::error)
  Eigen::Vector3f lo = Eigen::Vector3f::Zero(), hi = Eigen::Vector3f::Zero();  // the mesh's bounds
};
GpuMesh upload_mesh(const Gl& gl, const Mesh& mesh);

// An sRGB texture with mipmaps, repeating.
GlObject upload_texture(const Gl& gl, const io::Image& image);

// The ground: a 400 m square at y = 0, its uv in metres.
Mesh ground_plane();

// A colour and depth framebuffer (renderbuffers) of `samples` samples (0:
// none).
struct MultisampledTarget {
  GlObject fbo, color, depth;
};
MultisampledTarget multisampled_target(const Gl& gl, int width, int height, int samples, const char* what);

// A framebuffer of one float RGBA texture, sampled by texelFetch.
struct TextureTarget {
  GlObject fbo, texture;
};
TextureTarget float_target(const Gl& gl, int width, int height, const char* what);

// The single-sampled RGBA8 framebuffer frames are resolved into, the net
// drawn over (against its depth) and read back from.
struct ResolveTarget {
  GlObject fbo, color, depth;
};
ResolveTarget resolve_target(const Gl& gl, int width, int height);

// The sun's depth map, a 16-bit depth texture compared on lookup (for
// sampler2DShadow), bilinear, clamped to its edge.
TextureTarget shadow_map_target(const Gl& gl, int size);

}  // namespace swish::render
