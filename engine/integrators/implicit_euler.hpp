#pragma once
// Backward Euler for the coupled system (net and balls in one solve).

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

#include "engine/contacts/contact_response.hpp"
#include "engine/effects/effect.hpp"
#include "engine/model.hpp"
#include "engine/profile.hpp"
#include "engine/solvers/implicit_system.hpp"
#include "engine/solvers/pcg.hpp"
#include "engine/state.hpp"

namespace swish {

// Implicit Euler's buffers, reused across steps.
struct ImplicitBuffers {
  ForceBuffers forces;  // the step's forces at its start
  // Per spring (all kinds in order), the block A_s = alpha_s u u^T + beta_s I
  // of M - h df/dv - h^2 df/dx, before it is spread per adjacency entry.
  std::vector<SpringBlock> spring_block;
  Eigen::Matrix3Xd spring_y;  // per spring h^2 K_s (v_i - v_j), gathered into rhs
  ImplicitSystem system;      // A dv = rhs, with the ball-net contacts as rows
  PcgWorkspace pcg;
  double longest_edge_m = -1.0;  // the net's longest edge (found once)
  NetSupport support;            // one ball's contacts, for stopping it against the net
};

// Backward Euler after Baraff & Witkin 1998, linearised once per step:
//   (M - h D - h^2 K) dv = h (f0 + h K v0),  v1 = v0 + dv,  x1 = x0 + h v1,
// K = df/dx and D = df/dv of springs, dampers and drag; one preconditioned
// conjugate-gradient solve; pinned particles are left out of the system, so
// they hold exactly. Balls (whose forces do not depend on position) take the
// same backward step with their drag, in the same solve as the knots: the
// ball-net contacts are rows of the system (a velocity-level contact made
// stiff rather than exact: C_c = kappa times the contact's effective mass),
// held one-sided by letting go of any that pulls and solving again. A step
// that would move a spring's ends relative to each other by more than 0.3
// of its rest length (a heavy or fast ball flinging light knots) is not taken:
// it is taken as two half steps instead, up to 8 halvings deep, since the
// springs linearised where it began know nothing of the pull that builds up
// over such a move (a flat net's strings have no stiffness across them at
// rest), and the step would overshoot and gain energy.
void implicit_euler(const Model& model, State& s, double h, ImplicitBuffers& buf, Profile& profile);

}  // namespace swish
