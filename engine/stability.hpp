#pragma once
// How large a step the explicit integrators can take on a model, and the
// monitor that stops a run whose state blows up, with a diagnosis.

#include <array>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/model.hpp"
#include "engine/state.hpp"

namespace swish {

struct StabilityEstimate {
  double omega2_max = 0.0;   // highest eigenvalue of M^-1 K over the free particles, 1/s^2
  double gamma_max = 0.0;    // damping rate of that mode (Rayleigh quotient of M^-1 C), 1/s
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
// The scene's worst case over a run: the estimate at rest and at the states
// an implicit-Euler run of the model reaches (sampled every every_s for
// `seconds`), taking per integrator the smallest stable step seen.
StabilityEstimate probe_stability(const Model& model, double seconds, double every_s = 0.05);

// Why a run stopped: when, what was seen, the likely cause and a remedy.
class InstabilityError : public std::runtime_error {
 public:
  InstabilityError(double t_s, std::string symptom, std::string cause, std::string remedy);
  double t_s;
  std::string symptom, cause, remedy;
};

// Checks each step cheaply: every value finite, every speed under the bound,
// and (every few steps) the energy no more than the start plus what was
// injected (thrown balls) plus a tolerance.
class StabilityMonitor {
 public:
  StabilityMonitor(const Model& model, const State& s);
  // Energy the scene put in (a thrown ball's), J.
  void inject(double joules) { injected_j_ += joules; }
  // Throws InstabilityError when the state is not sound.
  void check(const Model& model, const State& s);
  double start_energy_j() const { return start_j_; }
  double injected_j() const { return injected_j_; }

 private:
  [[noreturn]] void fail(const Model& model, const State& s, const std::string& symptom) const;
  double start_j_ = 0.0, injected_j_ = 0.0;
  int since_energy_ = 0;
};

}  // namespace swish
