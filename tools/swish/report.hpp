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

// How the scene's local-global iterations converge (applies: the scene's
// integrator is local_global): the plain iteration's rate rho at the scene's
// dt, the share of a step's error its iterations leave, and the iterations
// that would leave 10%.
struct LocalGlobalReport {
  bool applies = false;
  double rho = 0.0, left = 0.0;
  int needed = 1;
};
LocalGlobalReport local_global_report(const Model& model);
// Its line of swish check's report (nothing when it does not apply).
void print_local_global(std::ostream& out, const Model& model, const LocalGlobalReport& report);
// The warning check prints when the iterations leave more than 10% of the
// error; empty otherwise.
std::string local_global_warning(const Model& model, const LocalGlobalReport& report);

}  // namespace swish::cli
