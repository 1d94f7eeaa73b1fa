#pragma once
// Work counters of the step, per effect: how many particles, springs or
// contact pairs each effect looked at. An absent effect's counter stays 0.

#include <array>
#include <cstdint>

#include "engine/model.hpp"

namespace swish {

struct Profile {
  std::array<std::int64_t, kEffectCount> work{};  // items processed per effect
  std::int64_t derivative_evaluations = 0;        // calls of the derivative function
  std::int64_t cg_iterations = 0;                 // implicit Euler: CG iterations in all
  std::int64_t solver_iterations = 0;             // local-global: iterations in all
  std::int64_t contacts = 0;                      // collision responses applied
  // Balls put back on their side of the net after their centre crossed a
  // cell in a step (collisions.hpp): contact that failed, made good.
  std::int64_t rescues = 0;
  // Implicit Euler: steps taken as two halves because the solved step moved
  // the net too far for the springs' linearisation (each halving counts).
  std::int64_t split_steps = 0;
  // Energy put in by moving bodies rather than by a force, J: the
  // gravitational energy of pushing a ball out of what it sank into (the
  // ground, the frame, another ball, the net) or back to where a sweep or
  // the side check put it; the springs' when knots found below the ground
  // are put back on it; and the potential energy strain limiting's
  // projection changes. The step hands what a step adds to the monitor as
  // injected.
  double projected_j = 0.0;
  void count(Effect e, std::int64_t n) { work[static_cast<int>(e)] += n; }
  std::int64_t of(Effect e) const { return work[static_cast<int>(e)]; }
};

}  // namespace swish
