#include "engine/strain_limit.hpp"

#include <algorithm>
#include <cmath>

#include "engine/energy.hpp"

namespace swish {

namespace {

// Sweeps at most. A 20 kg ball on a 4 kg net pinned at its corners, under
// local-global at dt 1/60 s and 10 iterations, leaves strings 21 % long, and
// pulling them back to 10 % takes up to 84 sweeps (50 left some at 10.6 %);
// sweeping forwards and backwards in turn took more (up to 122). Ordinary
// steps need one or two.
constexpr int kMaxSweeps = 200;
constexpr double kSlack = 1e-3;  // a sweep ends the work once all are within (1 + max) (1 + slack)

const SpringSet& strings(const Model& m) { return m.springs[static_cast<int>(SpringKind::kStructural)]; }

// One sweep over the strings in order.
void sweep(const Model& m, State& s) {
  const SpringSet& set = strings(m);
  const double limit = 1.0 + m.max_stretch;
  for (std::size_t k = 0; k < set.size(); ++k) {
    const Eigen::Index i = set.i[k], j = set.j[k];
    const double wi = m.inv_mass[i], wj = m.inv_mass[j], w = wi + wj;
    if (w == 0.0 || set.rest_m[k] <= 0.0) continue;
    const Eigen::Vector3d d = s.x.col(i) - s.x.col(j);
    const double l = d.norm(), bound = limit * set.rest_m[k];
    if (l <= bound) continue;
    const Eigen::Vector3d u = d / l;
    const double excess = l - bound;
    s.x.col(i) -= (wi / w * excess) * u;
    s.x.col(j) += (wj / w * excess) * u;
    const double separating = (s.v.col(i) - s.v.col(j)).dot(u);
    if (separating > 0.0) {
      s.v.col(i) -= (wi / w * separating) * u;
      s.v.col(j) += (wj / w * separating) * u;
    }
  }
}

}  // namespace

double max_string_stretch(const Model& m, const State& s) {
  const SpringSet& set = strings(m);
  double worst = 0.0;
  for (std::size_t k = 0; k < set.size(); ++k)
    if (set.rest_m[k] > 0.0) worst = std::max(worst, (s.x.col(set.i[k]) - s.x.col(set.j[k])).norm() / set.rest_m[k]);
  return worst;
}

void limit_strain(const Model& m, State& s, Profile& profile) {
  const double limit = 1.0 + m.max_stretch;
  profile.count(Effect::kStrainLimit, static_cast<std::int64_t>(strings(m).size()));
  if (max_string_stretch(m, s) <= limit * (1.0 + kSlack)) return;
  // Pulling knots back moves them (and their other springs): that change of
  // potential energy is what the effect puts in or takes out.
  const Energy before = energy(m, s);
  for (int it = 0; it < kMaxSweeps; ++it) {
    profile.count(Effect::kStrainLimit, static_cast<std::int64_t>(strings(m).size()));
    sweep(m, s);
    if (max_string_stretch(m, s) <= limit * (1.0 + kSlack)) break;
  }
  const Energy after = energy(m, s);
  profile.projected_j += (after.gravitational_j + after.spring_j) - (before.gravitational_j + before.spring_j);
}

}  // namespace swish
