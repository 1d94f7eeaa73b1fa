#pragma once
// Integrators over the whole coupled system (net and balls together). Each one
// advances the ODE part of the State by dt through the one derivative function
// (implicit Euler also reads the effects' linear terms) and knows nothing
// about what the forces are. Which integrator is what: integrator_info.

#include "engine/integrators/explicit_rk.hpp"
#include "engine/integrators/implicit_euler.hpp"
#include "engine/integrators/local_global.hpp"
#include "engine/model.hpp"
#include "engine/profile.hpp"
#include "engine/state.hpp"

namespace swish {

// How an integrator steps, and so how its stable step is found.
enum class IntegratorKind { kExplicitRK, kSymplecticEuler, kImplicitEuler, kLocalGlobal };

struct IntegratorInfo {
  IntegratorKind kind;
  const ButcherTableau* tableau;  // explicit Runge-Kutta methods: their tableau
  int force_evaluations;          // derivative evaluations a step (the CG's products aside)
};

// Every integrator's row; a missing one fails the build (-Werror=switch).
constexpr IntegratorInfo integrator_info(Integrator i) {
  switch (i) {
    case Integrator::kExplicitEuler:
      return {IntegratorKind::kExplicitRK, &kExplicitEulerTableau, 1};
    case Integrator::kSymplecticEuler:
      return {IntegratorKind::kSymplecticEuler, nullptr, 1};
    case Integrator::kMidpoint:
      return {IntegratorKind::kExplicitRK, &kMidpointTableau, 2};
    case Integrator::kRK4:
      return {IntegratorKind::kExplicitRK, &kRK4Tableau, 4};
    case Integrator::kImplicitEuler:
      return {IntegratorKind::kImplicitEuler, nullptr, 1};
    case Integrator::kLocalGlobal:
      return {IntegratorKind::kLocalGlobal, nullptr, 1};
    case Integrator::kCount:
      break;
  }
  return {IntegratorKind::kExplicitRK, nullptr, 0};
}

// Buffers the integrators stage in, reused across steps.
struct IntegratorBuffers {
  RkBuffers rk;              // explicit Runge-Kutta and symplectic Euler
  ImplicitBuffers implicit;  // implicit Euler
  LocalGlobalBuffers local_global;
};

// Advances s by h with the given integrator (time and counters untouched).
void integrate(Integrator integrator, const Model& model, State& s, double h, IntegratorBuffers& buf, Profile& profile);

}  // namespace swish
