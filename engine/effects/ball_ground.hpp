#pragma once
// A ball on the ground, at force level: the ground bears what pushes the
// ball into it (the reference's force cancellation). Its bounce, friction and
// rolling resistance are impulses of the collision stage (collisions.hpp),
// bounded by what the ground bore over the step.

#include "engine/effects/effect.hpp"

namespace swish {

class BallGround final : public ForceEffect {
 public:
  // Runs after every other effect on the balls: it cancels their sum.
  Effect id() const override { return Effect::kBallGround; }
  void add_ball_forces(const Model& m, const State& s, ForceBuffers& buf, Profile& profile) const override;
  bool acts_on_knots() const override { return false; }
};

}  // namespace swish
