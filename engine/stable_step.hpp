#pragma once
// How large a step each integrator can take on a model: the net's stiffest
// modes and their damping, against each integrator's stability region.

#include <array>
#include <vector>

#include "engine/model.hpp"
#include "engine/state.hpp"

namespace swish {

struct StabilityEstimate {
  double omega2_max = 0.0;  // highest eigenvalue of M^-1 K over the free particles, 1/s^2
  double gamma_max = 0.0;   // damping rate of that mode (Rayleigh quotient of M^-1 C), 1/s
  // The dampers' own fastest mode (highest eigenvalue of M^-1 C), 1/s, and
  // the stiffness of that mode (Rayleigh quotient of M^-1 K), 1/s^2: with
  // equal dampers on springs of unequal stiffness it is not the stiffest
  // mode, and it bounds explicit steps first.
  double gamma_top = 0.0;
  double omega2_at_gamma_top = 0.0;
  double max_stiffness_n_m = 0.0;  // stiffest spring kind in use
  double max_damper_n_s_m = 0.0;   // strongest damper in use
  double min_mass_kg = 0.0;        // lightest free particle
  // Largest stable dt per integrator, s: 0 = unstable at any dt,
  // infinity = unconditionally stable.
  std::array<double, kIntegratorCount> max_dt_s{};
};

// Whether the mode x'' = -w2 x - g x' stays bounded at step h under an
// explicit Runge-Kutta method of stability polynomial r (explicit_rk.hpp's
// stability_polynomial): |R(h lambda)| <= 1 at both of the mode's roots.
bool rk_mode_stable(const std::vector<double>& r, double h, double w2, double g);

// Estimated from the net's stiffest mode (power iteration on the springs'
// stiffness over the particle masses, at rest) and its damping: each
// integrator's amplification factor must stay within the unit circle for that
// mode and for the softer modes below it (damping taken proportional), and
// for the dampers' own fastest mode.
StabilityEstimate estimate_stability(const Model& model);
// The same at a state: the springs' directions there, and their tension's
// sideways stiffness (a taut net's transverse modes stiffen with its load).
StabilityEstimate estimate_stability(const Model& model, const State& s);
}  // namespace swish
