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
// impulse (the collision stage's rules), on the new velocities; `support`
// is scratch for one ball's contacts.
void contact_friction(const Model& m, State& s, const ImplicitSystem& b, NetSupport& support,
                      const std::vector<double>& impulse);

}  // namespace swish
