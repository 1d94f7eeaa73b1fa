#include "render/scene_assets.hpp"

#include "engine/limits.hpp"
#include "io/png_io.hpp"
#include "render/asset_import.hpp"
#include "render/view.hpp"

namespace swish::render {

RenderAssets load_scene_assets(const Scene& scene, int max_texture_side) {
  // A texture may take an eighth of the memory budget.
  const io::PngLimits limits{max_texture_side, static_cast<double>(memory_budget_bytes()) / 8.0};
  // A key the scene set is the scene's fault (bad input); swish's own asset
  // missing is the install's (another failure), and says where it looked.
  auto fail = [&](const AssetRef& ref, const std::exception& e) {
    if (!ref.key.empty())
      throw SceneError((ref.where.empty() ? scene.path + ": " : ref.where) + ref.key + ": " + e.what());
    throw std::runtime_error("swish's data: " + std::string(e.what()) + " (data folder " + ref.data +
                             ": set SWISH_DATA_DIR to a folder holding assets/, or reinstall)");
  };
  RenderAssets a;
  const SceneAssets& s = scene.assets;
  try {
    a.ball = load_mesh(s.ball_mesh.path);
  } catch (const std::exception& e) {
    fail(s.ball_mesh, e);
  }
  try {
    a.cylinder = load_mesh(s.frame_mesh.path);
  } catch (const std::exception& e) {
    fail(s.frame_mesh, e);
  }
  try {
    a.ball_texture = io::read_png(s.ball_texture.path, limits);
  } catch (const std::exception& e) {
    fail(s.ball_texture, e);
  }
  try {
    a.ground_texture = io::read_png(s.ground_texture.path, limits);
  } catch (const std::exception& e) {
    fail(s.ground_texture, e);
  }
  a.shapes = obstacle_meshes(scene.model);
  return a;
}

}  // namespace swish::render
