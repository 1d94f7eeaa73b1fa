#pragma once
// What the render tests share: the shipped assets, a frame drawn on a fresh
// context, a pixel's colour.

#include <string>

#include "io/png_io.hpp"
#include "render/asset_import.hpp"
#include "render/renderer.hpp"

namespace swish::render::testing_support {

inline const std::string kAssets = std::string(SWISH_SOURCE_DIR) + "/assets/";

inline RenderAssets assets() {
  return {load_mesh(kAssets + "ball.obj"),
          load_mesh(kAssets + "cylinder.obj"),
          io::read_png(kAssets + "ball.png"),
          io::read_png(kAssets + "ground.png"),
          {}};
}

struct Rgb {
  int r, g, b;
  int luma() const { return (299 * r + 587 * g + 114 * b) / 1000; }
};
inline Rgb at(const Image& img, int x, int y) {
  const std::uint8_t* p = img.row(y) + 4 * x;
  return {p[0], p[1], p[2]};
}

inline Image draw(const DrawList& list, GlBackend backend = GlBackend::kOsmesa, int samples = 4, int w = 160,
                  int h = 120) {
  auto ctx = make_gl_context(backend);
  Renderer r(*ctx, assets(), {w, h, samples, 1024});
  return r.draw(list);
}

}  // namespace swish::render::testing_support
