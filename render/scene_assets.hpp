#pragma once
// The assets a scene names, loaded for the renderer.

#include "renderer.hpp"
#include "scene_loader.hpp"

namespace swish::render {

// Throws SceneError "scene.toml: render.ball_mesh: path: what went wrong".
RenderAssets load_scene_assets(const Scene& scene);

}  // namespace swish::render
