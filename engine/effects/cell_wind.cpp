#include "engine/effects/cell_wind.hpp"

namespace swish {

namespace {

// A cell's doubled-area normal N = (x1 - x0) x (x2 - x0) (|N| = 2 A) and its
// knots' mean velocity.
struct CellMotion {
  Eigen::Vector3d normal2a, v_mean;
};

CellMotion cell_motion(const State& s, const std::array<std::int32_t, 3>& c) {
  const Eigen::Vector3d x0 = s.x.col(c[0]);
  return {(s.x.col(c[1]) - x0).cross(s.x.col(c[2]) - x0), (s.v.col(c[0]) + s.v.col(c[1]) + s.v.col(c[2])) / 3.0};
}

}  // namespace

void CellWind::add_net_forces(const Model& m, const State& s, ForceBuffers& buf, Profile& profile) const {
  // F = c A (n . r) n with A = |N| / 2, n = N / |N|: c (N . r) N / (2 |N|).
  for (const auto& cell : m.surface) {
    const CellMotion cm = cell_motion(s, cell);
    const double len = cm.normal2a.norm();
    if (!(len > 0.0)) continue;
    const Eigen::Vector3d third = (drag_n_s_m3 * cm.normal2a.dot(m.wind_m_s - cm.v_mean) / (6.0 * len)) * cm.normal2a;
    for (const std::int32_t k : cell) buf.f.col(k) += third;
  }
  profile.count(Effect::kCellWind, static_cast<std::int64_t>(m.surface.size()));
}

double CellWind::power_in(const Model& m, const State& s) const {
  // Each knot's third of c A (n . w) n times its velocity: the push on the cell's mean velocity.
  double watts = 0.0;
  for (const auto& cell : m.surface) {
    const CellMotion cm = cell_motion(s, cell);
    const double len = cm.normal2a.norm();
    if (!(len > 0.0)) continue;
    Eigen::Vector3d v_free = Eigen::Vector3d::Zero();
    for (const std::int32_t k : cell)
      if (m.inv_mass[k] != 0.0) v_free += s.v.col(k);
    watts += drag_n_s_m3 * cm.normal2a.dot(m.wind_m_s) / (6.0 * len) * cm.normal2a.dot(v_free);
  }
  return watts;
}

}  // namespace swish
