#pragma once
// Collision effects: after the integrator has moved everything, detect
// contacts within the tolerance epsilon that are approaching, answer them with
// impulses (restitution, and friction impulses that spin the balls when
// ball_spin is on), and push out what has sunk in.

#include <vector>

#include "engine/contacts/contact_response.hpp"
#include "engine/contacts/net_contacts.hpp"
#include "engine/model.hpp"
#include "engine/profile.hpp"
#include "engine/state.hpp"

namespace swish {

// Scratch space of the collision stage, reused across steps.
struct CollisionBuffers {
  NearKnots near;              // knots near the current ball
  double max_string_m = -1.0;  // longest structural spring, for the broad phase
  // Where the knots and balls were and how fast they moved when the step
  // began (remember()), for the swept tests of fast balls and the resting
  // contacts' test of whether the pair was approaching before the step.
  Eigen::Matrix3Xd x0, bx0, v0, bv0;
  bool have_start = false;
  NetSupport support;             // the current ball's net contacts this step
  std::vector<double> clearance;  // per ball, its distance from the nearest cell after ball_net (-1: unknown)

  // Keeps s's positions as the step's start, when a swept test may need them.
  void remember(const Model& model, const State& s);
};

// Runs every collision effect the Model lists, in a fixed order:
// net-ground, ball-ground, ball-ball, ball-frame, ball-net. Before them, a
// ball that moved more than half its radius relative to the net in the step
// is swept (continuous detection): its path is tested in sub-intervals of
// half a radius against the knots, strings and cells (moving linearly over
// the step) and the frame, and it is put back where it first touched, so the
// contact is answered there instead of the ball tunnelling through.
void respond_to_collisions(const Model& model, State& s, CollisionBuffers& buf, Profile& profile);

}  // namespace swish
