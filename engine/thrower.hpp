#pragma once
// The seeded thrower: the off-screen equivalent of the reference's throw
// button. Same seed, same throws.

#include <cstdint>
#include <vector>

#include "model.hpp"

namespace swish {

struct ThrowerSpec {
  std::uint32_t seed = 1;
  int count = 1;
  double first_s = 0.0;      // time of the first throw, s
  double interval_s = 1.0;   // time between throws, s
  Eigen::Vector3d aim_m{2.0, 1.0, 2.0};  // the reference's "init position"
  double radius_m = 0.3;
  double mass_kg = 1.0;
};

// The reference's rule: start = aim + (a, b, c) with a, b in 5..9 and c in
// 0..4 (integers), velocity = (aim - 2 start) * 2. Drawn from std::mt19937,
// whose sequence the C++ standard fixes, so throws match on every platform.
std::vector<Throw> seeded_throws(const ThrowerSpec& spec);

}  // namespace swish
