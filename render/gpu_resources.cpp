#include "render/gpu_resources.hpp"

#include <string>
#include <vector>

#include "render/mesh_lod.hpp"

namespace swish::render {

GpuMesh upload_mesh(const Gl& gl, const Mesh& mesh) {
  GpuMesh g;
  std::vector<std::uint32_t> index;
  for (const MeshLevel& l : mesh_levels(mesh)) {
    g.levels.push_back({static_cast<GLsizei>(index.size()), static_cast<GLsizei>(l.index.size())});
    g.errors.push_back(l.error);
    index.insert(index.end(), l.index.begin(), l.index.end());
  }
  if (mesh.vertices() > 0) {
    const auto p =
        Eigen::Map<const Eigen::Matrix3Xf>(mesh.position.data(), 3, static_cast<Eigen::Index>(mesh.vertices()));
    g.lo = p.rowwise().minCoeff();
    g.hi = p.rowwise().maxCoeff();
  }
  g.vao = GlObject(gl, GlKind::kVertexArray);
  gl.BindVertexArray(g.vao.id());
  for (GlObject& b : g.buffers) b = GlObject(gl, GlKind::kBuffer);
  const std::vector<float>* attrs[3] = {&mesh.position, &mesh.normal, &mesh.uv};
  const int sizes[3] = {3, 3, 2};
  for (int a = 0; a < 3; ++a) {
    gl.BindBuffer(GL_ARRAY_BUFFER, g.buffers[static_cast<std::size_t>(a)].id());
    gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(attrs[a]->size() * 4), attrs[a]->data(), GL_STATIC_DRAW);
    gl.EnableVertexAttribArray(static_cast<GLuint>(a));
    gl.VertexAttribPointer(static_cast<GLuint>(a), sizes[a], GL_FLOAT, GL_FALSE, 0, nullptr);
  }
  gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.buffers[3].id());
  gl.BufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(index.size() * 4), index.data(), GL_STATIC_DRAW);
  return g;
}

GlObject upload_texture(const Gl& gl, const io::Image& img) {
  GlObject t(gl, GlKind::kTexture);
  gl.BindTexture(GL_TEXTURE_2D, t.id());
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_SRGB8_ALPHA8, img.width, img.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                img.rgba.data());
  gl.GenerateMipmap(GL_TEXTURE_2D);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  return t;
}

Mesh ground_plane() {
  Mesh m;
  const float e = 200.0f;
  m.position = {-e, 0, -e, e, 0, -e, e, 0, e, -e, 0, e};
  m.normal = {0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0};
  m.uv = {-e, -e, e, -e, e, e, -e, e};
  m.index = {0, 2, 1, 0, 3, 2};
  return m;
}

namespace {

void check_complete(const Gl& gl, const std::string& what, const std::string& size = "") {
  if (gl.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw GlError("the " + what + " framebuffer is incomplete" + size);
}

GlObject renderbuffer(const Gl& gl, int samples, GLenum format, int width, int height) {
  GlObject rb(gl, GlKind::kRenderbuffer);
  gl.BindRenderbuffer(GL_RENDERBUFFER, rb.id());
  gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, width, height);
  return rb;
}

}  // namespace

MultisampledTarget multisampled_target(const Gl& gl, int width, int height, int samples, const char* what) {
  MultisampledTarget t;
  t.fbo = GlObject(gl, GlKind::kFramebuffer);
  gl.BindFramebuffer(GL_FRAMEBUFFER, t.fbo.id());
  t.color = renderbuffer(gl, samples, GL_RGBA8, width, height);
  gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, t.color.id());
  t.depth = renderbuffer(gl, samples, GL_DEPTH_COMPONENT24, width, height);
  gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, t.depth.id());
  check_complete(gl, what, " (" + std::to_string(width) + " x " + std::to_string(height) + ")");
  return t;
}

TextureTarget float_target(const Gl& gl, int width, int height, const char* what) {
  TextureTarget t;
  t.texture = GlObject(gl, GlKind::kTexture);
  gl.BindTexture(GL_TEXTURE_2D, t.texture.id());
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, width, height, 0, GL_RGBA, GL_FLOAT, nullptr);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  t.fbo = GlObject(gl, GlKind::kFramebuffer);
  gl.BindFramebuffer(GL_FRAMEBUFFER, t.fbo.id());
  gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, t.texture.id(), 0);
  check_complete(gl, what);
  return t;
}

ResolveTarget resolve_target(const Gl& gl, int width, int height) {
  ResolveTarget t;
  t.fbo = GlObject(gl, GlKind::kFramebuffer);
  gl.BindFramebuffer(GL_FRAMEBUFFER, t.fbo.id());
  t.color = GlObject(gl, GlKind::kRenderbuffer);
  gl.BindRenderbuffer(GL_RENDERBUFFER, t.color.id());
  gl.RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, t.color.id());
  t.depth = GlObject(gl, GlKind::kRenderbuffer);
  gl.BindRenderbuffer(GL_RENDERBUFFER, t.depth.id());
  gl.RenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
  gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, t.depth.id());
  check_complete(gl, "resolve");
  return t;
}

TextureTarget shadow_map_target(const Gl& gl, int size) {
  TextureTarget t;
  t.texture = GlObject(gl, GlKind::kTexture);
  gl.BindTexture(GL_TEXTURE_2D, t.texture.id());
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT16, size, size, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, nullptr);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  t.fbo = GlObject(gl, GlKind::kFramebuffer);
  gl.BindFramebuffer(GL_FRAMEBUFFER, t.fbo.id());
  gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, t.texture.id(), 0);
  gl.DrawBuffer(GL_NONE);
  gl.ReadBuffer(GL_NONE);
  check_complete(gl, "shadow");
  return t;
}

}  // namespace swish::render
