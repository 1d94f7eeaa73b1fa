#pragma once
// The collision stage's pairs, one file each (respond_to_collisions in
// collisions.cpp runs them in their fixed order): the net and the ground,
// a ball and the ground (ground_contacts.cpp), two balls (ball_ball.cpp),
// a ball and the frame (ball_frame.cpp), a ball and the net at the step's
// end (ball_net.cpp), a fast ball along its path (sweep.cpp) and a ball
// that crossed a cell (keep_sides.cpp). Internal to engine/contacts/.

#include <Eigen/Core>

#include "engine/contacts/collisions.hpp"
#include "engine/contacts/contact_response.hpp"
#include "engine/effects/effect.hpp"
#include "engine/geometry.hpp"
#include "engine/model.hpp"
#include "engine/profile.hpp"
#include "engine/state.hpp"

namespace swish {

// Gravitational energy a body of `mass` gains when moved by `move`, J.
inline double lift_energy(const Model& m, double mass, const Eigen::Vector3d& move) {
  return m.has(Effect::kGravity) ? -mass * m.gravity_m_s2.dot(move) : 0.0;
}

// The net's broad-phase reach: the longest string or cell edge (measured
// once, kept in buf).
double longest_string(const Model& m, CollisionBuffers& buf);

// A ball's contact with a static surface (the ground, an obstacle).
struct SurfaceContact {
  Vec3 normal;  // out of the surface, towards the ball
  double gap;   // the ball's surface to it (negative: sunk in)
  double restitution, friction, rolling_resistance;
};
void ball_on_surface(const Model& m, State& s, const BallBody& ball, const SurfaceContact& c, double load_n,
                     Profile& profile);

void net_ground(const Model& m, State& s, Profile& profile);
void ball_ground(const Model& m, State& s, Profile& profile);
void ball_ball(const Model& m, State& s, Profile& profile);
void ball_frame(const Model& m, State& s, Profile& profile);
void ball_net(const Model& m, State& s, CollisionBuffers& buf, Profile& profile);
void sweep_balls(const Model& m, State& s, CollisionBuffers& buf, Profile& profile);
void keep_sides(const Model& m, State& s, CollisionBuffers& buf, Profile& profile);
void ball_obstacles(const Model& m, State& s, Profile& profile);
void net_obstacles(const Model& m, State& s, Profile& profile);

}  // namespace swish
