#include "engine/contacts/collisions.hpp"

#include "engine/contacts/collision_pairs.hpp"

namespace swish {

void CollisionBuffers::remember(const Model& m, const State& s) {
  // The sweep and the side check need where the step began: copied when a
  // ball can meet the net or the frame.
  have_start =
      s.bx.cols() > 0 && (m.has(Effect::kBallNet) || m.has(Effect::kBallFrame) || m.has(Effect::kBallObstacle));
  if (!have_start) return;
  x0 = s.x;
  bx0 = s.bx;
  v0 = s.v;
  bv0 = s.bv;
}

void respond_to_collisions(const Model& m, State& s, CollisionBuffers& buf, Profile& profile) {
  if (m.has(Effect::kNetGround)) net_ground(m, s, profile);
  if (m.has(Effect::kNetObstacle)) net_obstacles(m, s, profile);
  const bool balls = s.bx.cols() > 0;
  if (!balls) return;
  sweep_balls(m, s, buf, profile);
  if (m.has(Effect::kBallGround)) ball_ground(m, s, profile);
  if (m.has(Effect::kBallBall)) ball_ball(m, s, profile);
  if (m.has(Effect::kBallFrame)) ball_frame(m, s, profile);
  if (m.has(Effect::kBallObstacle)) ball_obstacles(m, s, profile);
  if (m.has(Effect::kBallNet)) {
    ball_net(m, s, buf, profile);
    keep_sides(m, s, buf, profile);
  }
}

}  // namespace swish
