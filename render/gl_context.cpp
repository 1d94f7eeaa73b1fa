#include "render/gl_context.hpp"

namespace swish::render {

GlBackend parse_gl_backend(const std::string& name) {
  if (name == "auto") return GlBackend::kAuto;
  if (name == "osmesa") return GlBackend::kOsmesa;
  if (name == "egl") return GlBackend::kEgl;
  throw std::invalid_argument("unknown GL backend \"" + name + "\" (auto, osmesa or egl)");
}

const char* gl_backend_name(GlBackend backend) {
  switch (backend) {
    case GlBackend::kOsmesa:
      return "osmesa";
    case GlBackend::kEgl:
      return "egl";
    case GlBackend::kAuto:
      break;
  }
  return "auto";
}

std::unique_ptr<GlContext> make_gl_context(GlBackend backend) {
  if (backend == GlBackend::kOsmesa) {
    try {
      return make_osmesa_context();
    } catch (const GlError& e) {
      throw GlError(std::string(e.what()) + "; Debian: apt install libosmesa6, or use --gl auto or egl");
    }
  }
  if (backend == GlBackend::kEgl) return make_egl_context();
  std::string osmesa_error;
  try {
    return make_osmesa_context();
  } catch (const GlError& e) {
    osmesa_error = e.what();
  }
  try {
    auto ctx = make_egl_context();
    ctx->fallback_reason = osmesa_error;
    return ctx;
  } catch (const GlError& e) {
    throw GlError("no OpenGL context: " + osmesa_error + "; and " + e.what());
  }
}

}  // namespace swish::render
