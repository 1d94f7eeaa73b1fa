#include "frame_loop.hpp"

#include "view.hpp"

namespace swish::render {

void render_frames(const Scene& scene, Renderer& renderer, int fps, const std::vector<int>& frames,
                   const std::function<void(int, Image)>& frame, const std::function<bool()>& keep_going) {
  const Model& m = scene.model;
  State s = initial_state(m);
  Simulation sim(m, s);
  for (int k : frames) {
    if (keep_going && !keep_going()) return;
    sim.run_until(s, static_cast<double>(k) / fps);
    frame(k, renderer.draw(make_draw_list(m, s, scene.view)));
  }
}

}  // namespace swish::render
