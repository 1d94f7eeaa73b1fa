#pragma once
// The ball-net contacts an implicit step holds inside its solve (Baraff &
// Witkin's filtered CG, the reaction going back to the ball): each knot,
// string or cell a ball touches, or can reach within the step, is a stiff
// one-sided row of the system, kept one-sided by active sets; then friction
// and rolling resistance from each row's impulse.

#include <vector>

#include "engine/contacts/contact_response.hpp"
#include "engine/effects/effect.hpp"
#include "engine/model.hpp"
#include "engine/profile.hpp"
#include "engine/solvers/implicit_system.hpp"
#include "engine/solvers/pcg.hpp"
#include "engine/state.hpp"

namespace swish {

// This step's contacts (net_contacts.hpp) into the system's rows, each with
// its weight C_c (kappa times the contact's effective mass) and its target:
// close a gap at most to touching, or sink no deeper; their share of the
// right-hand side added. `forces` are the step's forces at its start.
void gather_contacts(const Model& m, const State& s, double h, const ForceBuffers& forces, double longest_edge_m,
                     ImplicitSystem& b, std::size_t n_all);

// Solves the system with its contacts one-sided: a contact that ends up
// pulling the ball to the net is let go, one let go (or not yet taken) that
// the new velocities would break is taken back, and the system solved again
// (3 solves at most). Returns each contact's impulse, N s (positive: it pushed).
std::vector<double> solve_with_holds(const Model& m, const State& s, ImplicitSystem& b, PcgWorkspace& w, double drag,
                                     std::size_t n_all, Profile& prof);

// Friction and rolling resistance at each contact that pushed, from its
// impulse (the collision stage's rules), on the balls' new velocities;
// `support` is scratch for one ball's contacts. The net's side of the
// friction impulses is not given to the knots but summed in b.reaction (a
// momentum per knot) for the caller to give through the step's own
// system (reaction_through_system). Returns whether there is any.
bool contact_friction(const Model& m, State& s, ImplicitSystem& b, NetSupport& support,
                      const std::vector<double>& impulse);

// The net's reaction to friction, b.reaction, through the step's system: the
// velocities change by A^-1 of it (one more solve, from zero, with the
// contacts' rows as they ended), not by the knots' free inverse mass times
// it. A light knot on stiff springs moves over a step as A says, not as a
// free particle: given the free-mass reaction, the peer net's knots were
// thrown sideways far enough to stretch their springs by many times the
// energy the friction took (with spin, 27.8 J from 20.3 J in 0.37 s; h^2 k
// / m = 166). b.dv and the warm start's history are kept.
void reaction_through_system(const Model& m, State& s, ImplicitSystem& b, PcgWorkspace& w, double drag, Profile& prof);

}  // namespace swish
