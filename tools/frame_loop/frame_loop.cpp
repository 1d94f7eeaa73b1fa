#include "tools/frame_loop/frame_loop.hpp"

#include <chrono>

#include "engine/energy.hpp"
#include "engine/monitor.hpp"
#include "engine/simulation.hpp"
#include "render/view.hpp"
#include "scene/camera_fit.hpp"

namespace swish::frames {

void render_frames(const Scene& scene, render::Renderer& renderer, int fps, const std::vector<int>& frames,
                   const std::function<void(int, io::Image)>& frame, const std::function<bool()>& keep_going,
                   RunStats* stats, const std::function<void(int, const State&)>& simulated) {
  const Model& m = scene.model;
  State s = initial_state(m);
  Simulation sim(m, s);
  double sim_wall_s = 0.0;
  // Where the run got to, once the loop ends (by an instability too).
  auto record = [&] {
    if (stats) *stats = {s.steps, s.t_s, energy(m, s).total(), sim_wall_s};
  };
  const ViewSpec view = framed_view(scene.view, renderer.aspect());
  // Frame k is drawn while frame k+1 is simulated (Renderer::submit), and
  // handed on once that is done; a stop or an instability hands on the
  // frame in hand first, as when each was drawn and handed on at once.
  int pending = -1;
  auto hand_on = [&] {
    if (pending < 0) return;
    const int k = pending;
    pending = -1;
    frame(k, renderer.take());
  };
  for (int k : frames) {
    if (keep_going && !keep_going()) break;
    const auto t0 = std::chrono::steady_clock::now();
    try {
      sim.run_until(s, static_cast<double>(k) / fps);
    } catch (const InstabilityError&) {
      sim_wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      record();
      hand_on();
      throw;
    }
    sim_wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (simulated) simulated(k, s);
    hand_on();
    renderer.submit(render::make_draw_list(m, s, view));
    pending = k;
  }
  hand_on();
  record();
}

}  // namespace swish::frames
