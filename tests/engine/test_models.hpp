#pragma once
// Small hand-built models for closed-form tests.

#include "engine/model.hpp"
#include "engine/state.hpp"

namespace swish::test {

// A model with `n` free particles of mass m at the given positions and no springs.
Model particles(const Eigen::Matrix3Xd& x, double mass_kg, const std::vector<Effect>& effects);

// One particle of mass m on a spring (stiffness k, damper c, rest length L) to
// a pinned anchor at the origin; the particle starts at (L + x0, 0, 0).
Model one_spring(double mass_kg, double k, double c, double rest_m, double x0_m);

// An empty world (no net particles) with balls thrown as given.
Model balls_only(const std::vector<Throw>& throws, const std::vector<Effect>& effects);

// The state hash after simulating `m` from its initial state for `seconds`.
std::uint64_t hash_after(const Model& m, double seconds);

// Every integrator, for parameterised tests.
std::vector<Integrator> all_integrators();

}  // namespace swish::test
