#pragma once
// Simulate and draw chosen frames of a scene: the loop swish render and swish
// snapshot share. Frame k shows the state at t = k / fps.

#include <functional>
#include <vector>

#include "renderer.hpp"
#include "scene_loader.hpp"
#include "simulation.hpp"

namespace swish::render {

// Calls `frame(k, image)` for each k of `frames` (ascending), simulating from
// t = 0. `keep_going()` is asked before each frame; returning false stops the
// loop early. InstabilityError passes through, after the last good frame.
void render_frames(const Scene& scene, Renderer& renderer, int fps, const std::vector<int>& frames,
                   const std::function<void(int, Image)>& frame, const std::function<bool()>& keep_going = {});

}  // namespace swish::render
