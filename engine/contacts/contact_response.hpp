#pragma once
// Impulses at a ball's contact: normal (with restitution), Coulomb friction
// at the contact point (which spins the ball) and rolling resistance, shared
// by the collision stage and implicit Euler's contacts.

#include <Eigen/Core>
#include <array>
#include <vector>

#include "engine/model.hpp"
#include "engine/state.hpp"

namespace swish {

// The ball side of a contact: its index, and what it needs for impulses.
struct BallBody {
  Eigen::Index b;
  double w;        // inverse mass, 1/kg
  double radius;   // m
  double inertia;  // kg m^2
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

// A ball whose sliding and rolling against a surface (moving at v_other,
// inverse mass w_other at the contact) one step's friction (mu S) and rolling
// resistance (c r S, S the normal impulse the contact bore) can take out
// together is stopped against it at once: its tangential velocity made the
// surface's, its spin zero (rolling and drilling). Returns whether it was; *impulse is the
// tangential impulse the ball got (the surface takes the opposite).
// Rolling resistance and friction applied one after the other would leave
// 5/7 of a slow roll each step, a creep that never ends.
bool stop_if_it_can(State& s, const BallBody& ball, const Eigen::Vector3d& n, const Eigen::Vector3d& v_other,
                    double w_other, double support, double mu, double rolling_resistance, Eigen::Vector3d* impulse);

// What one ball's contacts with the net bore in a step: each contact's knots,
// their share of an impulse (weight over mass) and its normal impulse, for
// stopping the ball against the net as a whole (stop_on_net).
struct NetSupport {
  struct Entry {
    std::array<std::int32_t, 3> knot;
    std::array<double, 3> share;
    int n;
    double jn;
  };
  std::vector<Entry> entries;
  double total = 0.0;
  // Sums weighted by jn: the contact points' velocities, their moves over
  // the step, their normals.
  Eigen::Vector3d v_sum = Eigen::Vector3d::Zero(), moved_sum = Eigen::Vector3d::Zero(), n_sum = Eigen::Vector3d::Zero();
  void clear();
  void add(const std::int32_t* knot, const double* share, int n, double jn, const Eigen::Vector3d& vp,
           const Eigen::Vector3d& moved, const Eigen::Vector3d& normal);
};

// stop_if_it_can against the net, with all the step's contacts of the ball
// as one support (their normal impulses summed, their normals and speeds
// averaged by them); the tangential impulse goes to their knots by each
// contact's share. A ball lying on several knots, strings and cells would
// otherwise keep creeping, each contact's own budget too small to stop it.
// Returns the ball's change of velocity (zero when it was not stopped).
// With `reaction`, the knots' side is added there as momentum (3 x n, for
// the caller to give through its own system) instead of to their velocities.
Eigen::Vector3d stop_on_net(const Model& m, State& s, const BallBody& ball, const NetSupport& support,
                            Eigen::Matrix3Xd* reaction = nullptr);

// The contact point's tangential velocity relative to a surface moving at v_other.
Eigen::Vector3d contact_slide(const State& s, const BallBody& ball, const Eigen::Vector3d& n,
                              const Eigen::Vector3d& v_other);

}  // namespace swish
