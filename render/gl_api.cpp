#include "render/gl_api.hpp"

#include <algorithm>

namespace swish::render {

Gl::Gl(const GlContext& ctx) {
#define SWISH_GL_LOAD(type, name)                      \
  name = reinterpret_cast<type>(ctx.proc("gl" #name)); \
  if (!name) throw GlError("the OpenGL context lacks gl" #name " (OpenGL 3.3 core is needed)");
  SWISH_GL_FUNCTIONS(SWISH_GL_LOAD)
#undef SWISH_GL_LOAD
}

int GlLimits::max_frame_side() const {
  return std::min({max_renderbuffer, max_viewport[0], max_viewport[1], max_texture});
}

GlLimits gl_limits(const GlContext& ctx) {
  const Gl gl(ctx);
  GlLimits l;
  gl.GetIntegerv(GL_MAX_SAMPLES, &l.max_samples);
  gl.GetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &l.max_renderbuffer);
  gl.GetIntegerv(GL_MAX_VIEWPORT_DIMS, l.max_viewport);
  gl.GetIntegerv(GL_MAX_TEXTURE_SIZE, &l.max_texture);
  return l;
}

}  // namespace swish::render
