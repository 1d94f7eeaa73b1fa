#pragma once
// The assets a scene names, loaded for the renderer.

#include "render/renderer.hpp"
#include "scene/scene_loader.hpp"

namespace swish::render {

// Throws SceneError "scene.toml: render.ball_mesh: path: what went wrong".
// Textures larger than max_texture_side (the GL's GL_MAX_TEXTURE_SIZE, when
// known) or an eighth of the memory budget are refused from their header.
RenderAssets load_scene_assets(const Scene& scene, int max_texture_side = 16384);

}  // namespace swish::render
