#pragma once
// Integrators over the whole coupled system (net and balls together). Each one
// advances the ODE part of the State by dt through the one derivative function
// (implicit Euler also asks for the spring and damper Jacobians) and knows
// nothing about what the forces are.

#include <Eigen/Core>
#include <array>
#include <vector>

#include "derivative.hpp"
#include "model.hpp"
#include "profile.hpp"
#include "state.hpp"

namespace swish {

// Implicit Euler: a spring's block alpha u u^T + beta I of the system,
// stored per adjacency entry for the solve. Single precision halves what
// each CG iteration reads; vectors and sums stay double.
using BlockReal = float;
struct SpringBlock {
  BlockReal u[3];
  BlockReal alpha, beta;
};

// Buffers the integrators stage in, reused across steps.
struct IntegratorBuffers {
  Rate k1, k2, k3, k4;
  State stage;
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
  // Knots held against a ball in the solve: the ball's index (-1: free), its
  // normal, and the velocity change the hold prescribes (3 x n_particles).
  std::vector<std::int32_t> contact_ball;
  Eigen::Matrix3Xd contact_n, dv_target;
};

// Advances s by h with the given integrator (time and counters untouched).
void integrate(Integrator integrator, const Model& model, State& s, double h, IntegratorBuffers& buf,
               Profile& profile);

// Backward Euler after Baraff & Witkin 1998, linearised once per step:
//   (M - h D - h^2 K) dv = h (f0 + h K v0),  v1 = v0 + dv,  x1 = x0 + h v1,
// K = df/dx and D = df/dv of springs, dampers and drag; one preconditioned
// conjugate-gradient solve; pinned particles are left out of the system, so
// they hold exactly. Balls (whose forces do not depend on position) take the
// same backward step with their drag.
void implicit_euler(const Model& model, State& s, double h, IntegratorBuffers& buf, Profile& profile);

}  // namespace swish
