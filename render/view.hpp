#pragma once
// The view: Model + State -> DrawList. The one place that reads the engine
// for drawing; the renderer sees only the DrawList.

#include "engine/model.hpp"
#include "engine/state.hpp"
#include "render/draw_list.hpp"
#include "scene/scene_loader.hpp"

namespace swish::render {

DrawList make_draw_list(const Model& model, const State& state, const ViewSpec& view);

}  // namespace swish::render
