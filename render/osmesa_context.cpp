// OSMesa, loaded at run time: swish builds without the OSMesa headers and
// runs where Mesa no longer ships it (removed in 25.1), falling back to EGL.
// The four functions and seven constants swish uses are declared here, as
// <GL/osmesa.h> (Mesa 22.3) defines them.

#include <dlfcn.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "render/gl_context.hpp"

namespace swish::render {

namespace {

constexpr int kOsmesaFormat = 0x22;
constexpr int kOsmesaRgba = 0x1908;  // GL_RGBA
constexpr int kOsmesaDepthBits = 0x30;
constexpr int kOsmesaProfile = 0x33;
constexpr int kOsmesaCoreProfile = 0x34;
constexpr int kOsmesaContextMajorVersion = 0x36;
constexpr int kOsmesaContextMinorVersion = 0x37;
constexpr unsigned kGlUnsignedByte = 0x1401;

using OsmesaHandle = struct osmesa_context*;
using CreateContextAttribs = OsmesaHandle (*)(const int* attribs, OsmesaHandle share);
using DestroyContext = void (*)(OsmesaHandle ctx);
using MakeCurrent = unsigned char (*)(OsmesaHandle ctx, void* buffer, unsigned type, int width, int height);
using GetProcAddress = void* (*)(const char* name);

// The library's entry points, loaded once and kept for the process's life
// (Mesa's libraries are not made to be unloaded).
struct OsmesaLibrary {
  CreateContextAttribs create = nullptr;
  DestroyContext destroy = nullptr;
  MakeCurrent make_current = nullptr;
  GetProcAddress get_proc = nullptr;
};

const OsmesaLibrary& osmesa_library() {
  static const OsmesaLibrary lib = [] {
    const char* env = std::getenv("SWISH_OSMESA_LIBRARY");
    const std::string name = env && *env ? env : "libOSMesa.so.8";
    void* handle = dlopen(name.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      const char* why = dlerror();
      throw GlError("OSMesa is not available (" + std::string(why ? why : name) + ")");
    }
    OsmesaLibrary l;
    l.create = reinterpret_cast<CreateContextAttribs>(dlsym(handle, "OSMesaCreateContextAttribs"));
    l.destroy = reinterpret_cast<DestroyContext>(dlsym(handle, "OSMesaDestroyContext"));
    l.make_current = reinterpret_cast<MakeCurrent>(dlsym(handle, "OSMesaMakeCurrent"));
    l.get_proc = reinterpret_cast<GetProcAddress>(dlsym(handle, "OSMesaGetProcAddress"));
    if (!l.create || !l.destroy || !l.make_current || !l.get_proc)
      throw GlError(name + " lacks OSMesaCreateContextAttribs (OSMesa 11.2 or newer is needed)");
    return l;
  }();
  return lib;
}

// OSMesa wants a colour buffer to make a context current; swish draws into
// framebuffer objects, so a 1 x 1 buffer is enough.
class OsmesaContext final : public GlContext {
 public:
  OsmesaContext() : lib_(osmesa_library()) {
    const int attribs[] = {kOsmesaFormat,
                           kOsmesaRgba,
                           kOsmesaDepthBits,
                           24,
                           kOsmesaProfile,
                           kOsmesaCoreProfile,
                           kOsmesaContextMajorVersion,
                           3,
                           kOsmesaContextMinorVersion,
                           3,
                           0};
    ctx_ = lib_.create(attribs, nullptr);
    if (!ctx_) throw GlError("OSMesa could not create an OpenGL 3.3 core context");
    make_current();
  }
  ~OsmesaContext() override { lib_.destroy(ctx_); }
  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;
  void* proc(const char* name) const override { return lib_.get_proc(name); }
  void make_current() override {
    if (!lib_.make_current(ctx_, pixel_.data(), kGlUnsignedByte, 1, 1))
      throw GlError("OSMesa could not make its context current");
  }
  GlBackend backend() const override { return GlBackend::kOsmesa; }

 private:
  const OsmesaLibrary& lib_;
  OsmesaHandle ctx_ = nullptr;
  std::vector<unsigned char> pixel_ = std::vector<unsigned char>(4);
};

}  // namespace

std::unique_ptr<GlContext> make_osmesa_context() { return std::make_unique<OsmesaContext>(); }

}  // namespace swish::render
