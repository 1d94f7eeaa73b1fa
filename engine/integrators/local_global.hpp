#pragma once
// The local-global step for mass-spring nets (Liu, Bargteil, O'Brien and
// Kavan, "Fast Simulation of Mass-Spring Systems", 2013), with Wang's
// Chebyshev acceleration (2015) as an option.

#include <Eigen/Core>
#include <vector>

#include "engine/contacts/contact_response.hpp"
#include "engine/contacts/global_holds.hpp"
#include "engine/effects/effect.hpp"
#include "engine/model.hpp"
#include "engine/profile.hpp"
#include "engine/solvers/global_matrix.hpp"
#include "engine/state.hpp"

namespace swish {

// The local-global step's buffers and its one factorisation, kept across steps.
struct LocalGlobalBuffers {
  ForceBuffers forces;  // the effects other than springs and dampers, at the step's start
  GlobalMatrix matrix;
  // Per spring (all kinds in order): h^2 ks, h kd (for the constant right-hand
  // side and the local step), rest length.
  std::vector<double> h2ks, hkd, rest;
  const Eigen::Matrix3Xd* x0 = nullptr;          // the knots at the step's start (during a step)
  const Eigen::Matrix3Xd* v0 = nullptr;          // their velocities there
  double drag = 0.0;                             // the linear drag on every body, N s/m
  Eigen::Matrix3Xd base;                         // per knot: the right-hand side's part fixed over the step
  Eigen::Matrix3Xd x, x_prev, x_next;            // iterates (pinned knots where they are)
  Eigen::Matrix<double, Eigen::Dynamic, 3> rhs;  // per free knot: the global solve's right-hand side
  std::vector<HeldBall> balls;                   // the balls the net may hold this step
  GlobalHolds holds;                             // the ball-net contacts held in the global solve
  bool choose_holds = false;                     // the next global solve chooses the step's contacts
  double longest_edge_m = -1.0;                  // the net's longest edge (found once)
  const State* start = nullptr;                  // the step's start and length (during a step)
  double h = 0.0;
  Eigen::Matrix3Xd ball_impulse;  // the net's push on each ball over the step, N s
  NetSupport support;             // friction at the holds: one ball's contacts (scratch)
  Eigen::Matrix3Xd reaction;      // friction's reaction on the knots, N s (scratch)
  // Chebyshev: the plain iteration's spectral radius, measured when the
  // matrix is factored (negative: not measured yet).
  double rho = -1.0;
  // Anderson: per free row, the step's objective at the iterate (summed in row order).
  std::vector<double> energy_row;
};

// One step of implicit Euler for the net, solved by `model.lg_iterations`
// local-global iterations:
//   minimise 1/(2 h^2) |x - y|_M^2 + E_springs(x) - x . f_ext,  y = x_n + h v_n,
// alternating the local step (each spring's end-to-end vector projected to its
// rest length) and the global step (A x = M y + h C x_n + h^2 (J d + f_ext)),
// then v = (x - x_n) / h. A = M + h c I + h C + h^2 L is constant: factored
// once (engine/solvers/global_matrix.hpp).
//
// Dampers: each is a dashpot along its spring, as under the other integrators.
// Its isotropic part -kd (v_i - v_j) is taken implicitly, as a Laplacian
// C = L_kd in the constant matrix (Rayleigh-like, but with each kind's own
// kd); what that adds across the spring, kd (I - u u^T)(v_i - v_j), is given
// back explicitly from the step's start. Along the spring the damper is then
// implicit and unconditionally stable; across it, it does nothing, as the
// dashpot does (a plain Rayleigh term would damp the net's swing and sag too).
// Drag and wind: -c v implicit on the diagonal, the rest of the wind explicit.
// Gravity, the ground's normal force and the other effects are taken
// explicitly from the step's start. Balls take a semi-implicit Euler step
// with their forces; the ball-net contacts are answered by the collision
// stage after the step (continuous detection and response), as for every
// integrator.
void local_global(const Model& model, State& s, double h, LocalGlobalBuffers& buf, Profile& profile);

// How fast the plain iterations converge on the scene's net at step h: the
// factor each shrinks a step's error by (the spectral radius), measured from
// the scene's first state over 40 iterations. Near 1 for stiff light nets at
// large steps (h^2 k / m large): the iterations are then the accuracy knob.
double local_global_rate(const Model& model, double h);

// Plain iterations at rate rho to leave `left` of a step's error (>= 1).
int iterations_to_converge(double rho, double left = 0.1);

}  // namespace swish
