#pragma once
// The stability monitor: stops a run whose state blows up, with a diagnosis
// that agrees with the stable-step estimate.

#include <stdexcept>
#include <string>

#include "engine/model.hpp"
#include "engine/state.hpp"

namespace swish {

// Why a run stopped: when, what was seen, the likely cause and a remedy.
class InstabilityError : public std::runtime_error {
 public:
  InstabilityError(double t_s, std::string symptom, std::string cause, std::string remedy);
  double t_s;
  std::string symptom, cause, remedy;
};

// Checks each step cheaply: every value finite, every speed under the bound,
// and (every few steps) the energy no more than the start plus what was
// injected (thrown balls, what the collision stage lifted, the wind's work)
// plus a tolerance.
class StabilityMonitor {
 public:
  StabilityMonitor(const Model& model, const State& s);
  // Energy put in from outside the energy's own terms, J: a thrown ball's,
  // Profile::projected_j's growth over a step, an outside effect's work.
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
