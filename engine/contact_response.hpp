#pragma once
// Impulses at a ball's contact: normal (with restitution), Coulomb friction
// at the contact point (which spins the ball) and rolling resistance, shared
// by the collision stage and implicit Euler's contacts.

#include <Eigen/Core>

#include "model.hpp"
#include "state.hpp"

namespace swish {

// The ball side of a contact: its index, and what it needs for impulses.
struct BallBody {
  Eigen::Index b;
  double w;       // inverse mass, 1/kg
  double radius;  // m
  double inertia; // kg m^2
};

BallBody ball_body(const Model& m, Eigen::Index b);

// Normal impulse magnitude for a closing speed vn < 0 between bodies of total
// inverse mass w_sum; speeds below the rest speed do not bounce.
double normal_impulse(double vn, double w_sum, double restitution, double rest_speed);

// Coulomb friction impulse at a ball's contact point, for ball_spin: it
// removes as much of the sliding velocity `slide` (contact point relative to
// the other body, tangential) as the normal impulse jn allows. `w_other` is the
// other body's inverse mass at the contact. Returns the impulse on the ball.
Eigen::Vector3d friction_impulse(const BallBody& ball, const Eigen::Vector3d& slide, double w_other, double jn,
                                 double mu);

// Applies an impulse at the ball's contact point -radius n (linear and angular).
void apply_ball_impulse(State& s, const BallBody& ball, const Eigen::Vector3d& n, const Eigen::Vector3d& impulse);

// Rolling resistance: an angular impulse of up to `angular_impulse` (N m s)
// against the ball's rolling spin (the part of w along the surface), never
// reversing it.
void roll_against(State& s, const BallBody& ball, const Eigen::Vector3d& n, double angular_impulse);

// The contact point's tangential velocity relative to a surface moving at v_other.
Eigen::Vector3d contact_slide(const State& s, const BallBody& ball, const Eigen::Vector3d& n,
                              const Eigen::Vector3d& v_other);

}  // namespace swish
