#pragma once
// The one derivative function every integrator calls: the force effects the
// Model lists, turned into the time derivative of the State.

#include <Eigen/Core>

#include "model.hpp"
#include "profile.hpp"
#include "state.hpp"

namespace swish {

// Scratch buffers of the derivative, reused across calls.
struct ForceBuffers {
  Eigen::Matrix3Xd f;    // particle forces (3 x n_particles), N
  Eigen::Matrix3Xd spring_f;  // each spring's force on its i end (3 x n_springs), N
  Eigen::Matrix3Xd bf;   // ball forces (3 x n_balls), N
  Eigen::Matrix3Xd btau; // ball torques (3 x n_balls), N m
};

// Speeds below this are where the knots' ground friction stops being
// Coulomb's constant force and fades linearly to zero, so that resting
// contact does not chatter. (A ball's ground friction is an impulse of the
// collision stage, with no such speed.)
inline constexpr double kFrictionRegularization_m_s = 0.01;

// Sums the force effects on particles and balls into buf (forces, N; torques, N m).
void accumulate_forces(const Model& model, const State& s, ForceBuffers& buf, Profile& profile);

// out = d(state)/dt: velocities, accelerations, quaternion rates, angular accelerations.
void evaluate(const Model& model, const State& s, Rate& out, ForceBuffers& buf, Profile& profile);

// per_particle += the per-spring values gathered onto their particles: + on
// the i end, - on the j end, each particle's sum in a fixed order.
void gather_spring_values(const Model& model, const Eigen::Matrix3Xd& per_spring, Eigen::Matrix3Xd& per_particle);

// Moment of inertia of a solid ball, kg m^2.
inline double ball_inertia(double mass_kg, double radius_m) { return 0.4 * mass_kg * radius_m * radius_m; }

}  // namespace swish
