#pragma once
// The seeded thrower: the off-screen equivalent of the reference's throw
// button. Same seed, same throws.

#include <cstdint>
#include <vector>

#include "engine/model.hpp"

namespace swish {

enum class ThrowRule {
  kAimed,      // starts drawn as the reference draws them, velocity solved to land at the target
  kReference,  // the reference's rule, literal: velocity (aim - 2 start) * 2
  kShots,      // starts drawn uniformly in a box (from_lo..from_hi), velocity solved as kAimed's
};

struct ThrowerSpec {
  ThrowRule rule = ThrowRule::kAimed;
  std::uint32_t seed = 1;
  int count = 1;
  double first_s = 0.0;                  // time of the first throw, s
  double interval_s = 1.0;               // time between throws, s
  Eigen::Vector3d aim_m{2.0, 1.0, 2.0};  // the reference's "init position"
  double radius_m = 0.3;
  double mass_kg = 1.0;
  // Aimed: the point the ball's centre passes through, coming down (the
  // centre of the net's top opening, at the rim's height), and how: the
  // apex's height above that point (the ball rises there, or starts higher
  // and only falls), or, when flight_s > 0, the time to get there.
  Eigen::Vector3d target_m{2.0, 2.5, 2.0};
  double apex_above_target_m = 1.0;
  double flight_s = 0.0;
  // Shots: the box the starts are drawn in, and how far each shot's target
  // may lie from target_m (drawn in the horizontal square of that half side).
  Eigen::Vector3d from_lo{-3.0, 1.5, -0.5}, from_hi{-3.0, 2.5, 0.5};
  double target_spread_m = 0.0;
  // What the ball flies through: gravity, and the linear drag c (w - v) of
  // still air (air_drag_n_s_m, wind zero) and of the wind, summed.
  Eigen::Vector3d gravity_m_s2{0.0, -9.8, 0.0};
  double drag_n_s_m = 0.0;
  Eigen::Vector3d drag_force_n{0.0, 0.0, 0.0};  // the wind's push on a ball at rest, c_wind w
};

// Reference: start = aim + (a, b, c) with a, b in 5..9 and c in 0..4
// (integers), velocity = (aim - 2 start) * 2. Aimed: the same starts, and the
// velocity whose flight under gravity and linear drag (solved in closed form)
// passes through the target at the chosen time. Drawn from std::mt19937,
// whose sequence the C++ standard fixes, so throws match on every platform.
std::vector<Throw> seeded_throws(const ThrowerSpec& spec);

// The aimed rule's velocity from `start` through spec.target_m.
Eigen::Vector3d aimed_velocity(const ThrowerSpec& spec, const Eigen::Vector3d& start);

// Where a ball launched from `start` at `velocity` is after `seconds` under
// gravity, linear drag and wind as `spec` has them, and the Magnus lift
// S (spin x v) of a spin kept constant (coefficient_kg = S; 0: none):
// RK4 in 1,000 steps, for saying how far a solved shot misses when Magnus
// lift, which the closed form leaves out, bends it.
Eigen::Vector3d flight_position(const ThrowerSpec& spec, const Eigen::Vector3d& start, const Eigen::Vector3d& velocity,
                                const Eigen::Vector3d& spin, double coefficient_kg, double seconds);

// The time aimed_velocity takes to the target (the flight time, or the
// drag-free rise to the apex and fall from it).
double aimed_flight_s(const ThrowerSpec& spec, const Eigen::Vector3d& start);

}  // namespace swish
