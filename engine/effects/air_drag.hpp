#pragma once
// Air drag: -c v on every knot and ball (the Model's air_drag_n_s_m), linear
// in the velocity, so the implicit solve takes it on its diagonal.

#include "engine/effects/effect.hpp"

namespace swish {

class AirDrag final : public KnotForceEffect {
 public:
  Effect id() const override { return Effect::kAirDrag; }
  void add_knot_forces(const Model& m, const State& s, ForceBuffers& buf, std::size_t begin,
                       std::size_t end) const override;
  void count_work(const Model& m, const State& s, Profile& profile) const override;
  void add_ball_forces(const Model& m, const State& s, ForceBuffers& buf, Profile& profile) const override;
  void add_linear_terms(const Model& m, LinearTerms& terms) const override;
};

}  // namespace swish
