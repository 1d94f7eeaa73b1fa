#pragma once
// Magnus lift: a spinning ball moving through still air is pushed sideways,
// F = S (omega x v), with one coefficient S for every ball (`[magnus]
// coefficient_kg`; for a ball of radius r in air of density rho, S is about
// rho pi r^3 / 2 at low spin, 0.0033 kg for r = 0.12 m; the default is
// smaller, a softly spinning ball). The force is normal to the velocity, so it
// does no work: it only turns the path, about omega at the rate S |omega| / m.
// Linear in v but not symmetric (a rotation), so the implicit solve takes it
// explicitly; its rate is far below the net's, so it adds nothing to the
// stable-step estimate.

#include "engine/effects/effect.hpp"

namespace swish {

class MagnusLift final : public ForceEffect {
 public:
  double coefficient_kg = 0.001;  // S, kg: F = S (omega x v)
  Effect id() const override { return Effect::kMagnus; }
  void add_ball_forces(const Model& m, const State& s, ForceBuffers& buf, Profile& profile) const override;
  bool acts_on_knots() const override { return false; }
};

}  // namespace swish
