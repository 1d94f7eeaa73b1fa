#pragma once
// GL objects owned like memory: each handle deletes its object when it goes,
// so nothing leaks when a constructor throws half way (a shader that does not
// compile, a framebuffer the driver refuses).

#include <utility>

#include "render/gl_api.hpp"

namespace swish::render {

enum class GlKind { kBuffer, kVertexArray, kTexture, kFramebuffer, kRenderbuffer, kShader, kProgram };

class GlObject {
 public:
  GlObject() = default;
  // A new object of that kind (glGen* or glCreate*).
  GlObject(const Gl& gl, GlKind kind);
  // A shader of that stage (GL_VERTEX_SHADER, GL_FRAGMENT_SHADER).
  static GlObject shader(const Gl& gl, GLenum stage);
  ~GlObject() { reset(); }
  GlObject(GlObject&& o) noexcept { *this = std::move(o); }
  GlObject& operator=(GlObject&& o) noexcept {
    if (this != &o) {
      reset();
      gl_ = std::exchange(o.gl_, nullptr);
      kind_ = o.kind_;
      id_ = std::exchange(o.id_, 0u);
    }
    return *this;
  }
  GlObject(const GlObject&) = delete;
  GlObject& operator=(const GlObject&) = delete;

  GLuint id() const { return id_; }
  // Deletes the object now (a handle may be reset more than once).
  void reset();

 private:
  GlObject(const Gl& gl, GlKind kind, GLuint id) : gl_(&gl), kind_(kind), id_(id) {}
  const Gl* gl_ = nullptr;
  GlKind kind_ = GlKind::kBuffer;
  GLuint id_ = 0;
};

}  // namespace swish::render
