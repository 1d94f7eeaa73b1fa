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
// check --knots: "knot,x_m,y_m,z_m,pinned,sets" and a row per knot.
void print_knots(std::ostream& out, const Scene& scene);

// The warning check prints when the scene's dt exceeds its integrator's stable
// step; empty when it does not.
std::string stability_warning(const Model& model, const StabilityEstimate& est);

// How the scene's local-global iterations converge (applies: the scene's
// integrator is local_global): the plain iteration's rate rho at the scene's
// dt, the share of a step's error its iterations leave, and the iterations
// that would leave 10%.
// What a user sees of it: the net alone (no balls) settling from rest for
// settle_s, under the scene's iterations and under a converged solve
// (reference_iterations, with Chebyshev): the knots' largest distance from
// the converged path (gap_m) against the largest distance a knot moved on it
// (motion_m).
struct LocalGlobalReport {
  bool applies = false;
  double rho = 0.0, left = 0.0;
  int needed = 1;
  double settle_s = 0.0, gap_m = 0.0, motion_m = 0.0;
  int reference_iterations = 0;
};
LocalGlobalReport local_global_report(const Model& model);
// Its line of swish check's report (nothing when it does not apply).
void print_local_global(std::ostream& out, const Model& model, const LocalGlobalReport& report);
// The warning check prints when the settling net strays from the converged
// path by more than a tenth of its motion; empty otherwise.
std::string local_global_warning(const Model& model, const LocalGlobalReport& report);

}  // namespace swish::cli
