#pragma once
// Wind: drag relative to air moving at the Model's wind_m_s, c (w - v) on
// every knot and ball (c = wind_drag_n_s_m). Its -c v part is linear, for the
// implicit solve's diagonal; its c w part pushes, and the monitor counts the
// work of that push as energy put in.

#include "engine/effects/effect.hpp"

namespace swish {

class Wind final : public KnotForceEffect {
 public:
  Effect id() const override { return Effect::kWind; }
  void add_knot_forces(const Model& m, const State& s, ForceBuffers& buf, std::size_t begin,
                       std::size_t end) const override;
  void count_work(const Model& m, const State& s, Profile& profile) const override;
  void add_ball_forces(const Model& m, const State& s, ForceBuffers& buf, Profile& profile) const override;
  void add_linear_terms(const Model& m, LinearTerms& terms) const override;
  bool puts_power_in() const override { return true; }
  // c w . (sum of the free knots' and the balls' velocities), W.
  double power_in(const Model& m, const State& s) const override;
};

}  // namespace swish
