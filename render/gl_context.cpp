#include "render/gl_context.hpp"

#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>

#include "scene/scene_error.hpp"

namespace swish::render {

namespace {

// Mesa 22.3's llvmpipe keys its on-disk shader cache by the LLVM version and
// the CPU's features, not by the settings that change the code it makes:
// shaders cached by a run at the default vector width (256 bits here) and
// loaded by a run with LP_NATIVE_VECTOR_WIDTH=128 corrupt the heap (glibc's
// "double free or corruption" inside the first draw; an empty cache, or
// MESA_SHADER_CACHE_DISABLE, and the same run is clean). Mesa's bug, not
// swish's memory (valgrind finds no write of swish's, and the run passes
// under it); avoided here: a run with such a setting gets a cache folder of
// its own, named by the settings, beside Mesa's usual one. A width llvmpipe
// cannot draw at is refused before any work.
void keep_shader_caches_apart() {
  // llvmpipe (Mesa 22.3.6, LLVM 15) makes working code at 128 and 256 bits
  // only: 32, 64, 100, 512, 1024, 0 or -5 end in SIGSEGV or SIGFPE in the
  // first draw. Mesa reads the variable with strtoll (base 0) and ignores
  // text that is no number; so does this.
  if (const char* v = std::getenv("LP_NATIVE_VECTOR_WIDTH"); v && *v) {
    char* end = nullptr;
    const long long width = std::strtoll(v, &end, 0);
    if (end != v && width != 128 && width != 256)
      throw SceneError(std::string("LP_NATIVE_VECTOR_WIDTH=") + v +
                       ": llvmpipe draws at 128 or 256 bits only (other widths crash it); set 128 or 256, or unset "
                       "it for the CPU's own");
  }
  std::string key;
  for (const char* var : {"LP_NATIVE_VECTOR_WIDTH", "GALLIVM_PERF"})
    if (const char* v = std::getenv(var); v && *v) {
      key += std::string(key.empty() ? "" : "-") + var + "=";
      for (const char* c = v; *c; ++c) key += std::isalnum(static_cast<unsigned char>(*c)) ? *c : '_';
    }
  if (key.empty()) return;
  const char* disabled = std::getenv("MESA_SHADER_CACHE_DISABLE");
  if (disabled && std::string(disabled) != "false" && std::string(disabled) != "0") return;
  std::string base;
  if (const char* d = std::getenv("MESA_SHADER_CACHE_DIR"); d && *d)
    base = d;
  else if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x)
    base = std::string(x) + "/mesa_shader_cache";
  else if (const char* h = std::getenv("HOME"); h && *h)
    base = std::string(h) + "/.cache/mesa_shader_cache";
  // A second context, or a child swish that inherited the setting, finds
  // the folder set already.
  const std::string leaf = "/swish-" + key;
  if (base.size() >= leaf.size() && base.compare(base.size() - leaf.size(), leaf.size(), leaf) == 0) return;
  std::error_code ec;
  const std::string dir = base + leaf;
  if (!base.empty()) std::filesystem::create_directories(dir, ec);
  if (base.empty() || ec)
    ::setenv("MESA_SHADER_CACHE_DISABLE", "true", 1);
  else
    ::setenv("MESA_SHADER_CACHE_DIR", dir.c_str(), 1);
}

}  // namespace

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
  keep_shader_caches_apart();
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
