#pragma once
// The view: Model + State -> DrawList. The one place that reads the engine
// for drawing; the renderer sees only the DrawList.

#include "render/draw_list.hpp"
#include "engine/model.hpp"
#include "scene/scene_loader.hpp"
#include "engine/state.hpp"

namespace swish::render {

DrawList make_draw_list(const Model& model, const State& state, const ViewSpec& view);

}  // namespace swish::render
