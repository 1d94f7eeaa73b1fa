#pragma once
// Collision effects: after the integrator has moved everything, detect
// contacts within the tolerance epsilon that are approaching, answer them with
// impulses (restitution, and friction impulses that spin the balls when
// ball_spin is on), and push out what has sunk in.

#include <vector>

#include "model.hpp"
#include "profile.hpp"
#include "state.hpp"

namespace swish {

// Scratch space of the collision stage, reused across steps.
struct CollisionBuffers {
  std::vector<std::int32_t> near;      // particles near the current ball
  std::vector<std::uint8_t> is_near;   // (n_particles)
  double max_string_m = -1.0;          // longest structural spring, for the broad phase
};

// Runs every collision effect the Model lists, in a fixed order:
// net-ground, ball-ground, ball-ball, ball-frame, ball-net.
void respond_to_collisions(const Model& model, State& s, CollisionBuffers& buf, Profile& profile);

}  // namespace swish
