#pragma once
// The view: Model + State -> DrawList. The one place that reads the engine
// for drawing; the renderer sees only the DrawList.

#include "engine/model.hpp"
#include "engine/state.hpp"
#include "render/draw_list.hpp"
#include "render/mesh.hpp"
#include "scene/scene_loader.hpp"

namespace swish::render {

DrawList make_draw_list(const Model& model, const State& state, const ViewSpec& view);

// The shapes the obstacles are drawn with (RenderAssets::shapes): a unit
// cube centred at the origin, a unit square in the x-z plane facing +y,
// then each mesh obstacle's triangles where they lie, flat shaded (an open
// mesh's twice, one per side).
std::vector<Mesh> obstacle_meshes(const Model& model);

// How far a plane obstacle is drawn: a square this wide about its point.
inline constexpr float kPlaneDrawnM = 40.0f;

}  // namespace swish::render
