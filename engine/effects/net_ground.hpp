#pragma once
// The knots on the ground, at force level as the reference states it: a knot
// within tolerance of the plane and not moving away has the pushing part of
// its force cancelled, and feels Coulomb friction against its slide. (The
// collision stage then takes out what sank in; collisions.hpp.)

#include "engine/effects/effect.hpp"

namespace swish {

// Speeds below this are where the knots' ground friction stops being
// Coulomb's constant force and fades linearly to zero, so that resting
// contact does not chatter. (A ball's ground friction is an impulse of the
// collision stage, with no such speed.)
inline constexpr double kFrictionRegularization_m_s = 0.01;

class NetGround final : public KnotForceEffect {
 public:
  // Runs after every other effect on the knots: it cancels their sum.
  Effect id() const override { return Effect::kNetGround; }
  void add_knot_forces(const Model& m, const State& s, ForceBuffers& buf, std::size_t begin,
                       std::size_t end) const override;
  void count_work(const Model& m, const State& s, Profile& profile) const override;
};

}  // namespace swish
