#pragma once
// A headless OpenGL context behind one interface: OSMesa (loaded at run time;
// Debian 12's Mesa 22.3 gives OpenGL 4.5 core on llvmpipe) or EGL surfaceless
// (Mesa removed OSMesa in 25.1). "auto" takes OSMesa where it is there and EGL
// otherwise; both draw the same pixels on one Mesa. Rendering goes to
// framebuffer objects either way.

#include <memory>
#include <stdexcept>
#include <string>

namespace swish::render {

enum class GlBackend { kAuto, kOsmesa, kEgl };

// "auto" / "osmesa" / "egl"; throws std::invalid_argument on anything else.
GlBackend parse_gl_backend(const std::string& name);
// "osmesa" / "egl" / "auto".
const char* gl_backend_name(GlBackend backend);

class GlError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class GlContext {
 public:
  virtual ~GlContext() = default;
  // The address of a GL function of this context, or nullptr.
  virtual void* proc(const char* name) const = 0;
  // Makes this context current on the calling thread.
  virtual void make_current() = 0;
  // The backend this context runs on (never kAuto).
  virtual GlBackend backend() const = 0;
  // Why kAuto passed over OSMesa, or empty.
  std::string fallback_reason;
};

// A GL 3.3+ core context current on the calling thread. Throws GlError
// saying what failed (for kAuto, both backends' reasons). The environment
// variable SWISH_OSMESA_LIBRARY names the OSMesa library to load instead of
// libOSMesa.so.8.
std::unique_ptr<GlContext> make_osmesa_context();
std::unique_ptr<GlContext> make_egl_context();
std::unique_ptr<GlContext> make_gl_context(GlBackend backend);

}  // namespace swish::render
