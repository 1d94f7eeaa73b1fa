#include "gl_api.hpp"

namespace swish::render {

Gl::Gl(const GlContext& ctx) {
#define SWISH_GL_LOAD(type, name)                                                   \
  name = reinterpret_cast<type>(ctx.proc("gl" #name));                              \
  if (!name) throw GlError("the OpenGL context lacks gl" #name " (OpenGL 3.3 core is needed)");
  SWISH_GL_FUNCTIONS(SWISH_GL_LOAD)
#undef SWISH_GL_LOAD
}

}  // namespace swish::render
