#pragma once
// Explicit Runge-Kutta methods as data: one stepper over a Butcher tableau
// (as MuJoCo's RK4 is), knowing nothing about forces. Explicit Euler,
// midpoint and classical RK4 are three tableaus; each one's stability
// polynomial, which the stable-step estimate reads, comes from its tableau.

#include <array>
#include <vector>

#include "engine/effects/effect.hpp"
#include "engine/model.hpp"
#include "engine/profile.hpp"
#include "engine/state.hpp"

namespace swish {

inline constexpr int kMaxStages = 4;

// c_i = sum_j a_ij (the system is autonomous, so c is not stored); the
// weights b_i = weight[i] / denominator, kept as whole numbers over one
// denominator so that a step is h / denominator times an exact sum.
struct ButcherTableau {
  int stages = 1;
  std::array<std::array<double, kMaxStages>, kMaxStages> a{};  // a[i][j], j < i
  std::array<double, kMaxStages> weight{};
  double denominator = 1.0;
};

inline constexpr ButcherTableau kExplicitEulerTableau{1, {}, {1.0}, 1.0};
inline constexpr ButcherTableau kMidpointTableau{2, {{{}, {0.5}}}, {0.0, 1.0}, 1.0};
inline constexpr ButcherTableau kRK4Tableau{4, {{{}, {0.5}, {0.0, 0.5}, {0.0, 0.0, 1.0}}}, {1.0, 2.0, 2.0, 1.0}, 6.0};

// The stages' rates and the stage state, reused across steps.
struct RkBuffers {
  std::array<Rate, kMaxStages> k;
  State stage;
  ForceBuffers forces;
};

// One step of h: stage i evaluated at s + h sum_j a_ij k_j, then
// s += (h / denominator) sum_i weight_i k_i.
void explicit_rk(const ButcherTableau& t, const Model& m, State& s, double h, RkBuffers& b, Profile& profile);

// The stability polynomial's coefficients R(z) = sum_k r_k z^k (r_0 = 1):
// r_k = b^T A^(k-1) 1, the amplification of y' = lambda y per step at z = h lambda.
std::vector<double> stability_polynomial(const ButcherTableau& t);

}  // namespace swish
