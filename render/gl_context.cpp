#include "render/gl_context.hpp"

namespace swish::render {

GlBackend parse_gl_backend(const std::string& name) {
  if (name == "osmesa") return GlBackend::kOsmesa;
  if (name == "egl") return GlBackend::kEgl;
  throw std::invalid_argument("unknown GL backend \"" + name + "\" (osmesa or egl)");
}

std::unique_ptr<GlContext> make_gl_context(GlBackend backend) {
  return backend == GlBackend::kEgl ? make_egl_context() : make_osmesa_context();
}

}  // namespace swish::render
