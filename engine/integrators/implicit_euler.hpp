#pragma once
// Backward Euler for the coupled system (net and balls in one solve).

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

#include "engine/contact_response.hpp"
#include "engine/effects/effect.hpp"
#include "engine/model.hpp"
#include "engine/net_contacts.hpp"
#include "engine/profile.hpp"
#include "engine/state.hpp"

namespace swish {

// Implicit Euler: a spring's block alpha u u^T + beta I of the system,
// stored per adjacency entry for the solve. Single precision halves what
// each CG iteration reads; vectors and sums stay double.
using BlockReal = float;
struct SpringBlock {
  BlockReal u[3];
  BlockReal alpha, beta;
};

// Implicit Euler's buffers, reused across steps.
struct ImplicitBuffers {
  ForceBuffers forces;
  // Implicit Euler: per spring (all kinds in order), the block
  // A_s = alpha_s u u^T + beta_s I of  M - h df/dv - h^2 df/dx.
  std::vector<SpringBlock> spring_block;
  Eigen::Matrix3Xd spring_y;             // per spring h^2 K_s (v_i - v_j), gathered into rhs
  std::vector<SpringBlock> adj_block;   // the blocks again, per adjacency entry
  Eigen::Matrix3Xd rhs, dv, r, z, p, p_next, q;  // CG vectors (3 x n_particles)
  std::vector<std::array<double, 6>> precond;  // block-Jacobi inverse per particle (xx yy zz xy xz yz)
  std::vector<double> partial_pq;               // CG: per block partial p.q
  std::vector<std::array<double, 2>> partial;  // CG: per block partial r.z and r.r
  // Ball-net contacts of the step (net_contacts.hpp), solved with it. The
  // solve's unknowns are the knots' velocity changes, then the balls'
  // (3 x (n_particles + n_balls)). Contact c adds C_c J_c^T J_c to the
  // system, J_c v = n . (v_ball - sum_k w_k v_k), and C_c J_c^T (target_c -
  // J_c v0) to the right-hand side: a stiff, one-sided row that the solve
  // meets together with the springs.
  std::vector<NetContact> contacts;
  std::vector<double> contact_c, contact_target;
  std::vector<std::uint8_t> contact_on;
  std::vector<double> contact_s;  // per team part, per contact: J_c of the CG direction
  // Per particle (n_particles + n_balls), its contacts: entries (contact, slot
  // k, or -1 for the ball) at contact_entry[contact_start[p] .. contact_start[p + 1]).
  std::vector<std::int32_t> contact_start;
  std::vector<std::array<std::int32_t, 2>> contact_entry;
  double longest_edge_m = -1.0;
  NetSupport support;  // one ball's contacts, for stopping it against the net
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
