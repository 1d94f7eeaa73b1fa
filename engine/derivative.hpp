#pragma once
// The one derivative function every integrator calls: the Model's force
// effects (engine/effects/), summed and turned into the time derivative of
// the State.

#include <Eigen/Core>

#include "engine/effects/effect.hpp"
#include "engine/model.hpp"
#include "engine/profile.hpp"
#include "engine/state.hpp"

namespace swish {

// Sums the Model's force effects on knots and balls into buf (forces, N;
// torques, N m), in the canonical order of Effect.
void accumulate_forces(const Model& model, const State& s, ForceBuffers& buf, Profile& profile);

// The grain for parallel_for over the knots that splits them as the force
// pass does (on nets big enough for it to run on several threads), so each
// core updates the knots whose forces it summed.
std::size_t knot_grain(const Model& m);

// out = d(state)/dt: velocities, accelerations, quaternion rates, angular accelerations.
void evaluate(const Model& model, const State& s, Rate& out, ForceBuffers& buf, Profile& profile);

// Moment of inertia of a solid ball, kg m^2.
inline double ball_inertia(double mass_kg, double radius_m) { return 0.4 * mass_kg * radius_m * radius_m; }

}  // namespace swish
