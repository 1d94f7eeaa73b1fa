#pragma once
// Energies of a state, J: the kinetic energy, and what the Model's force
// effects store (engine/effects/: gravity's and the springs').

#include "engine/model.hpp"
#include "engine/state.hpp"

namespace swish {

struct Energy {
  double kinetic_j = 0.0;        // particles and balls, translation and spin
  double gravitational_j = 0.0;  // relative to the ground plane (gravity on)
  double spring_j = 0.0;         // 1/2 ks (l - L0)^2 over all springs (springs on)
  double total() const { return kinetic_j + gravitational_j + spring_j; }
};

Energy energy(const Model& model, const State& s);

// Spring energy alone, J (0 without the springs effect).
double spring_energy(const Model& model, const State& s);

// Kinetic plus gravitational energy of ball b alone, J.
double ball_energy(const Model& model, const State& s, Eigen::Index b);

// Whether some force effect puts energy in from outside (the wind's push).
bool has_power_in(const Model& model);
// The power the force effects put in from outside at s, W. The stability
// monitor counts its work as energy put in.
double power_in(const Model& model, const State& s);

}  // namespace swish
