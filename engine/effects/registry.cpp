#include "engine/effects/registry.hpp"

#include "engine/effects/air_drag.hpp"
#include "engine/effects/ball_ground.hpp"
#include "engine/effects/cell_wind.hpp"
#include "engine/effects/dampers.hpp"
#include "engine/effects/gravity.hpp"
#include "engine/effects/magnus.hpp"
#include "engine/effects/net_ground.hpp"
#include "engine/effects/springs.hpp"
#include "engine/effects/wind.hpp"

namespace swish {

std::shared_ptr<ForceEffect> make_force_effect(Effect e) {
  switch (e) {
    case Effect::kGravity:
      return std::make_shared<Gravity>();
    case Effect::kSprings:
      return std::make_shared<Springs>();
    case Effect::kDampers:
      return std::make_shared<Dampers>();
    case Effect::kAirDrag:
      return std::make_shared<AirDrag>();
    case Effect::kWind:
      return std::make_shared<Wind>();
    case Effect::kMagnus:
      return std::make_shared<MagnusLift>();
    case Effect::kCellWind:
      return std::make_shared<CellWind>();
    case Effect::kNetGround:
      return std::make_shared<NetGround>();
    case Effect::kBallGround:
      return std::make_shared<BallGround>();
    // The collision stage's (collisions.hpp) and the strain limit's.
    case Effect::kBallBall:
    case Effect::kBallNet:
    case Effect::kBallFrame:
    case Effect::kBallSpin:
    case Effect::kStrainLimit:
    case Effect::kBallObstacle:
    case Effect::kNetObstacle:
    case Effect::kCount:
      return nullptr;
  }
  return nullptr;
}

}  // namespace swish
