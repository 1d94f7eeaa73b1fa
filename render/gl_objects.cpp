#include "render/gl_objects.hpp"

namespace swish::render {

GlObject::GlObject(const Gl& gl, GlKind kind) : gl_(&gl), kind_(kind) {
  switch (kind) {
    case GlKind::kBuffer:
      gl.GenBuffers(1, &id_);
      break;
    case GlKind::kVertexArray:
      gl.GenVertexArrays(1, &id_);
      break;
    case GlKind::kTexture:
      gl.GenTextures(1, &id_);
      break;
    case GlKind::kFramebuffer:
      gl.GenFramebuffers(1, &id_);
      break;
    case GlKind::kRenderbuffer:
      gl.GenRenderbuffers(1, &id_);
      break;
    case GlKind::kShader:
      throw GlError("a shader needs its stage: GlObject::shader");
    case GlKind::kProgram:
      id_ = gl.CreateProgram();
      break;
  }
  if (id_ == 0) throw GlError("the OpenGL context gave no name for a new object");
}

GlObject GlObject::shader(const Gl& gl, GLenum stage) {
  const GLuint id = gl.CreateShader(stage);
  if (id == 0) throw GlError("the OpenGL context gave no name for a new shader");
  return GlObject(gl, GlKind::kShader, id);
}

void GlObject::reset() {
  if (id_ == 0) return;
  switch (kind_) {
    case GlKind::kBuffer:
      gl_->DeleteBuffers(1, &id_);
      break;
    case GlKind::kVertexArray:
      gl_->DeleteVertexArrays(1, &id_);
      break;
    case GlKind::kTexture:
      gl_->DeleteTextures(1, &id_);
      break;
    case GlKind::kFramebuffer:
      gl_->DeleteFramebuffers(1, &id_);
      break;
    case GlKind::kRenderbuffer:
      gl_->DeleteRenderbuffers(1, &id_);
      break;
    case GlKind::kShader:
      gl_->DeleteShader(id_);
      break;
    case GlKind::kProgram:
      gl_->DeleteProgram(id_);
      break;
  }
  id_ = 0;
}

}  // namespace swish::render
