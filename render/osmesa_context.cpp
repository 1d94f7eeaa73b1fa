// The only file that includes OSMesa.

#include <GL/osmesa.h>

#include <vector>

#include "render/gl_context.hpp"

namespace swish::render {

namespace {

// OSMesa wants a colour buffer to make a context current; swish draws into
// framebuffer objects, so a 1 x 1 buffer is enough.
class OsmesaContext final : public GlContext {
 public:
  OsmesaContext() {
    const int attribs[] = {OSMESA_FORMAT,
                           OSMESA_RGBA,
                           OSMESA_DEPTH_BITS,
                           24,
                           OSMESA_PROFILE,
                           OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION,
                           3,
                           OSMESA_CONTEXT_MINOR_VERSION,
                           3,
                           0};
    ctx_ = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!ctx_) throw GlError("OSMesa could not create an OpenGL 3.3 core context (is libosmesa6 installed?)");
    make_current();
  }
  ~OsmesaContext() override { OSMesaDestroyContext(ctx_); }
  void* proc(const char* name) const override { return reinterpret_cast<void*>(OSMesaGetProcAddress(name)); }
  void make_current() override {
    if (!OSMesaMakeCurrent(ctx_, pixel_.data(), 0x1401 /* GL_UNSIGNED_BYTE */, 1, 1))
      throw GlError("OSMesa could not make its context current");
  }

 private:
  OSMesaContext ctx_ = nullptr;
  std::vector<unsigned char> pixel_ = std::vector<unsigned char>(4);
};

}  // namespace

std::unique_ptr<GlContext> make_osmesa_context() { return std::make_unique<OsmesaContext>(); }

}  // namespace swish::render
