#pragma once
// The stable step over a run: the estimate at the states a short implicit
// run of the scene reaches. Above the step (it runs one), so apart from the
// estimate, which the step's monitor uses.

#include "engine/model.hpp"
#include "engine/stable_step.hpp"

namespace swish {

// The scene's worst case over a run: the estimate at rest and at the states
// an implicit-Euler run of the model reaches (sampled every every_s for
// `seconds`), taking per integrator the smallest stable step seen.
StabilityEstimate probe_stability(const Model& model, double seconds, double every_s = 0.05);

}  // namespace swish
