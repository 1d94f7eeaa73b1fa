#pragma once
// Plain-text reports of a model and a state, shared by the subcommands.

#include <ostream>
#include <string>

#include "engine/model.hpp"
#include "engine/stable_step.hpp"
#include "scene/scene_loader.hpp"

namespace swish::cli {

// "0.001" style: up to 4 significant digits.
std::string num(double v, int digits = 4);

// The model, as swish check prints it.
void print_model(std::ostream& out, const Scene& scene, const StabilityEstimate& est);

// The warning check prints when the scene's dt exceeds its integrator's stable
// step; empty when it does not.
std::string stability_warning(const Model& model, const StabilityEstimate& est);

}  // namespace swish::cli
