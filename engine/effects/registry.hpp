#pragma once
// The force effects by name: the one place an effect is registered.

#include <memory>

#include "engine/effects/effect.hpp"

namespace swish {

// The force effect `e` (its parameters as the Model gives them), or null for
// an effect of the collision stage (ball_ball, ball_net, ...).
std::shared_ptr<ForceEffect> make_force_effect(Effect e);

}  // namespace swish
