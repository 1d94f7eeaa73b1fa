#include "thrower.hpp"

#include <random>

namespace swish {

std::vector<Throw> seeded_throws(const ThrowerSpec& spec) {
  std::mt19937 rng(spec.seed);
  // Integers lo..hi from the raw generator (not a distribution, whose output the
  // standard leaves to the library).
  auto pick = [&](int lo, int hi) { return lo + static_cast<int>(rng() % static_cast<unsigned>(hi - lo + 1)); };
  std::vector<Throw> out;
  for (int n = 0; n < spec.count; ++n) {
    Throw t;
    t.time_s = spec.first_s + n * spec.interval_s;
    const int a = pick(5, 9), b = pick(5, 9), c = pick(0, 4);
    t.position_m = spec.aim_m + Eigen::Vector3d(a, b, c);
    t.velocity_m_s = (spec.aim_m - 2.0 * t.position_m) * 2.0;
    t.radius_m = spec.radius_m;
    t.mass_kg = spec.mass_kg;
    out.push_back(t);
  }
  return out;
}

}  // namespace swish
