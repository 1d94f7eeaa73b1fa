#pragma once
// DrawList -> Image on a GL context: sky, textured ground, lit meshes, the
// net's strings and knots as shaded impostors, a shadow-casting sun plus sky
// fill, shadow mapping; the solid scene under 4x MSAA through a multisampled
// framebuffer and a resolve, the net over it single-sampled with analytic
// edge coverage.

#include <memory>
#include <string>

#include "io/image.hpp"
#include "render/draw_list.hpp"
#include "render/gl_context.hpp"
#include "render/mesh.hpp"

namespace swish::render {

using io::Image;

struct RenderAssets {
  Mesh ball;      // unit sphere
  Mesh cylinder;  // radius 1, y from 0 to 1
  Image ball_texture;
  Image ground_texture;
  std::vector<Mesh> shapes;  // obstacle_meshes(model) (render/view.hpp)
};

// The shadow map's size for a frame: about 1.6 texels per pixel of the
// frame's longer side, a power of two from 512 to 4096 (1280 x 720: 2048,
// 640 x 360: 1024, 320 x 180: 512), so that a small frame does not pay a
// large frame's shadow pass and shadows keep their sharpness in pixels.
int shadow_map_for(int width, int height);

struct RenderOptions {
  int width = 1280, height = 720;
  int samples = 4;        // MSAA samples (1: none)
  int shadow_map = 2048;  // shadow map size, texels (shadow_map_for the frame)
};

// Where a frame's time went, ms.
struct FrameTimings {
  double draw_ms = 0.0;      // issuing and finishing the GL work (every pass up to the read-back)
  double readback_ms = 0.0;  // glReadPixels and the row flip
  // Asked for (by_pass), each pass is finished before the next starts (so
  // the total is a little more than without) and timed on its own.
  bool by_pass = false;
  // (meshes_ms: the meshes and the frame's joints; impostors_ms: the net's
  // pass after the resolve, the solid scene's depth included.)
  double shadow_ms = 0.0, background_ms = 0.0, ground_ms = 0.0, meshes_ms = 0.0, impostors_ms = 0.0, resolve_ms = 0.0;
};

class Renderer {
 public:
  // The context must be current and outlive the renderer.
  Renderer(const GlContext& ctx, const RenderAssets& assets, RenderOptions options);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Draws one frame and reads it back.
  Image draw(const DrawList& list, FrameTimings* timings = nullptr);

  // The same in two halves: submit() hands the frame's GL work to the
  // driver and returns while it is drawn (llvmpipe rasterizes on threads of
  // its own, so the caller can simulate the next frame meanwhile); take()
  // waits for it and reads it back. One frame at a time: submit() twice, or
  // take() or draw() in between, is a logic error. The image is draw()'s.
  void submit(const DrawList& list);
  Image take();

  // The frame's width / height.
  double aspect() const;

  // GL_RENDERER and GL_VERSION of the context.
  std::string gl_renderer() const;
  std::string gl_version() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace swish::render
