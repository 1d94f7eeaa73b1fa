// Per-frame milliseconds of the render pipeline for the reference basket at
// 1280 x 720 with shadows and 4x MSAA: simulation, view, drawing, read-back
// and PNG encoding, and frames per second end to end (frames simulated,
// drawn and written by the PNG pool, as swish render does).
//
//   build/swish_render_bench [frames=90] [WIDTHxHEIGHT] [samples=4] [shadow map=sized to the frame]

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>

#include "engine/simulation.hpp"
#include "io/frame_writer.hpp"
#include "io/png_io.hpp"
#include "render/renderer.hpp"
#include "render/scene_assets.hpp"
#include "render/view.hpp"
#include "scene/scene_loader.hpp"

using namespace swish;
using Clock = std::chrono::steady_clock;

static double ms(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

// Each pass's mean milliseconds, every pass finished before the next (a
// little slower in all than drawing without).
static render::FrameTimings by_pass(const Scene& scene, render::Renderer& renderer, int frames, int fps) {
  State p = initial_state(scene.model);
  Simulation sim_p(scene.model, p);
  render::FrameTimings passes;
  for (int k = 0; k < frames; ++k) {
    sim_p.run_until(p, static_cast<double>(k) / fps);
    render::FrameTimings ft;
    ft.by_pass = true;
    (void)renderer.draw(render::make_draw_list(scene.model, p, scene.view), &ft);
    passes.shadow_ms += ft.shadow_ms / frames;
    passes.background_ms += ft.background_ms / frames;
    passes.ground_ms += ft.ground_ms / frames;
    passes.meshes_ms += ft.meshes_ms / frames;
    passes.impostors_ms += ft.impostors_ms / frames;
    passes.resolve_ms += ft.resolve_ms / frames;
    passes.draw_ms += ft.draw_ms / frames;
  }
  return passes;
}

// End to end, ms: the PNG pool encodes while the next frames simulate and
// draw, and, as swish render does (tools/frame_loop), frame k is drawn
// while frame k+1 is simulated.
static double end_to_end_ms(const Scene& scene, render::Renderer& renderer, int frames, int fps) {
  const std::string dir = (std::filesystem::temp_directory_path() / "swish_render_bench_frames").string();
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  State e = initial_state(scene.model);
  Simulation sim(scene.model, e);
  const auto start = Clock::now();
  {
    io::FrameWriter writer(dir, 2, 4);
    for (int k = 0; k < frames; ++k) {
      sim.run_until(e, static_cast<double>(k) / fps);
      if (k > 0) writer.submit(k - 1, renderer.take());
      renderer.submit(render::make_draw_list(scene.model, e, scene.view));
    }
    writer.submit(frames - 1, renderer.take());
    writer.finish();
  }
  const double total = ms(start, Clock::now());
  std::filesystem::remove_all(dir);
  return total;
}

static void print_passes(const render::FrameTimings& passes) {
  std::printf("    by pass, each finished before the next (%.2f ms/frame in all):\n", passes.draw_ms);
  std::printf("      shadow map       %7.2f ms\n", passes.shadow_ms);
  std::printf("      background       %7.2f ms (cached sky and ground, copied)\n", passes.background_ms);
  std::printf("      shadowed ground  %7.2f ms\n", passes.ground_ms);
  std::printf("      meshes           %7.2f ms (balls, frame and its joints)\n", passes.meshes_ms);
  std::printf("      resolve          %7.2f ms (4x MSAA to one sample)\n", passes.resolve_ms);
  std::printf("      net              %7.2f ms (solid scene's depth, then strings and knots single-sampled)\n",
              passes.impostors_ms);
}

int main(int argc, char** argv) {
  if (argc > 1 && (argv[1][0] == '-' || std::atoi(argv[1]) <= 0)) {
    std::printf(
        "usage: swish_render_bench [frames=90] [WIDTHxHEIGHT=1280x720] [samples=4] [shadow map=sized to the frame]\n");
    return std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h" ? 0 : 2;
  }
  const int frames = argc > 1 ? std::atoi(argv[1]) : 90;
  int w = 1280, h = 720;
  if (argc > 2) std::sscanf(argv[2], "%dx%d", &w, &h);
  const int samples = argc > 3 ? std::atoi(argv[3]) : 4, shadow_given = argc > 4 ? std::atoi(argv[4]) : 0;
  const int shadow = shadow_given > 0 ? shadow_given : render::shadow_map_for(w, h);
  const Scene scene = load_scene(std::string(SWISH_SOURCE_DIR) + "/scenes/basket.toml");
  auto ctx = render::make_gl_context(render::GlBackend::kOsmesa);
  render::Renderer renderer(*ctx, render::load_scene_assets(scene), {w, h, samples, shadow});
  const int fps = 30;

  // Warm-up: llvmpipe compiles its shader variants on first use.
  {
    State w0 = initial_state(scene.model);
    for (int k = 0; k < 3; ++k) renderer.draw(render::make_draw_list(scene.model, w0, scene.view));
  }
  // Stage by stage, one frame at a time.
  State s = initial_state(scene.model);
  Simulation sim(scene.model, s);
  double sim_ms = 0, view_ms = 0, draw_ms = 0, read_ms = 0, png_ms = 0;
  const std::string tmp = (std::filesystem::temp_directory_path() / "swish_render_bench.png").string();
  for (int k = 0; k < frames; ++k) {
    const auto t0 = Clock::now();
    sim.run_until(s, static_cast<double>(k) / fps);
    const auto t1 = Clock::now();
    const render::DrawList list = render::make_draw_list(scene.model, s, scene.view);
    const auto t2 = Clock::now();
    render::FrameTimings ft;
    const io::Image img = renderer.draw(list, &ft);
    const auto t3 = Clock::now();
    io::write_png(tmp, img);
    const auto t4 = Clock::now();
    sim_ms += ms(t0, t1);
    view_ms += ms(t1, t2);
    draw_ms += ft.draw_ms;
    read_ms += ft.readback_ms;
    png_ms += ms(t3, t4);
  }
  std::filesystem::remove(tmp);

  const render::FrameTimings passes = by_pass(scene, renderer, frames, fps);

  const double total = end_to_end_ms(scene, renderer, frames, fps);

  std::printf("render bench: reference basket, %d frames of %d x %d, %dx MSAA, %d shadow map, %s\n", frames, w, h,
              samples, shadow, renderer.gl_renderer().c_str());
  std::printf("  simulation   %7.2f ms/frame (%d steps of %g s)\n", sim_ms / frames,
              static_cast<int>(1.0 / fps / scene.model.dt_s), scene.model.dt_s);
  std::printf("  view         %7.2f ms/frame\n", view_ms / frames);
  std::printf("  drawing      %7.2f ms/frame\n", draw_ms / frames);
  print_passes(passes);
  std::printf("  read-back    %7.2f ms/frame\n", read_ms / frames);
  std::printf("  PNG encoding %7.2f ms/frame (one thread)\n", png_ms / frames);
  std::printf("  end to end   %7.2f frames/s (%.1f ms/frame; PNG pool of 2 threads)\n", frames * 1000.0 / total,
              total / frames);
  return 0;
}
