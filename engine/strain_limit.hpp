#pragma once
// Strain limiting after Provot 1995: after each step, a string (structural
// spring) stretched beyond (1 + max_stretch) times its rest length has its
// ends pulled back to that length, in proportion to their inverse masses, and
// their separating speed along it removed (an inextensible string's limit).
// Sweeps in a fixed order until every string is within the bound (to 0.1% of
// it) or a sweep cap is reached.

#include "engine/model.hpp"
#include "engine/profile.hpp"
#include "engine/state.hpp"

namespace swish {

// The largest stretch l / L0 over the structural springs.
double max_string_stretch(const Model& model, const State& s);

void limit_strain(const Model& model, State& s, Profile& profile);

}  // namespace swish
