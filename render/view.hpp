#pragma once
// The view: Model + State -> DrawList. The one place that reads the engine
// for drawing; the renderer sees only the DrawList.

#include "draw_list.hpp"
#include "model.hpp"
#include "scene_loader.hpp"
#include "state.hpp"

namespace swish::render {

DrawList make_draw_list(const Model& model, const State& state, const ViewSpec& view);

}  // namespace swish::render
