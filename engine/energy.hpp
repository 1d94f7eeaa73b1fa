#pragma once
// Energies of a state, J, counting only the effects the Model has on.

#include "model.hpp"
#include "state.hpp"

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

// The power the wind's push (c w, its part of c (w - v)) puts into the free
// particles and balls, W (0 without the wind effect). The stability monitor
// counts its work as energy put in.
double wind_power(const Model& model, const State& s);

}  // namespace swish
