#pragma once
// Wind on the net's cells: each triangle of the net's surface feels the air
// moving at the Model's wind_m_s as a pressure along its normal,
//   F = c A (n . (w - v_cell)) n,
// A the cell's area, n its unit normal, v_cell the mean of its three knots'
// velocities, c = `[cell_wind] drag_n_s_m3` (N per m^2 of cell per m/s of
// wind across it), a third of F on each knot. Unlike the `wind` effect (drag
// on every knot alike), a cell edge-on to the wind feels nothing, and a net
// across it is pushed as a sail. The c w part pushes and the monitor counts
// its work as energy put in; the -c v part couples the three knots of a
// cell, which the implicit solve's per-knot terms cannot hold, so it takes
// the whole force explicitly.

#include "engine/effects/effect.hpp"

namespace swish {

class CellWind final : public ForceEffect {
 public:
  double drag_n_s_m3 = 1.0;  // c, N s/m^3
  Effect id() const override { return Effect::kCellWind; }
  void add_net_forces(const Model& m, const State& s, ForceBuffers& buf, Profile& profile) const override;
  bool puts_power_in() const override { return true; }
  // The power of the c A (n . w) n part on the cells' mean velocities, W.
  double power_in(const Model& m, const State& s) const override;
};

}  // namespace swish
