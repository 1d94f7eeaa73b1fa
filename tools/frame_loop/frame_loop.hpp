#pragma once
// Simulate and draw chosen frames of a scene: the loop swish render and swish
// snapshot share. Frame k shows the state at t = k / fps.

#include <cstdint>
#include <functional>
#include <vector>

#include "engine/state.hpp"
#include "render/renderer.hpp"
#include "scene/scene_loader.hpp"

namespace swish::frames {

// Where the simulation got to: steps, simulated time and energy of the last
// state simulated (the failed one, after an instability).
struct RunStats {
  std::int64_t steps = 0;
  double t_s = 0.0;
  double energy_j = 0.0;
  double simulation_wall_s = 0.0;  // wall time spent simulating (not drawing)
};

// Calls `frame(k, image)` for each k of `frames` (ascending), simulating from
// t = 0. `keep_going()` is asked before each frame; returning false stops the
// loop early. InstabilityError passes through, after the last good frame.
// `stats`, when given, is filled in when the loop ends (or stops).
// `simulated`, when given, is called with each frame's state as soon as it
// is simulated (before that frame's image is handed on).
void render_frames(const Scene& scene, render::Renderer& renderer, int fps, const std::vector<int>& frames,
                   const std::function<void(int, io::Image)>& frame, const std::function<bool()>& keep_going = {},
                   RunStats* stats = nullptr, const std::function<void(int, const State&)>& simulated = {});

}  // namespace swish::frames
