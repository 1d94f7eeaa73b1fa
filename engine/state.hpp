#pragma once
// The State: everything that changes as the scene runs. Copying a State is how
// integrators stage and how tools rewind.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>

#include "engine/model.hpp"

namespace swish {

struct State {
  double t_s = 0.0;        // simulated time, s (written by step)
  std::int64_t steps = 0;  // steps taken (written by step)

  Eigen::Matrix3Xd x;  // particle positions (3 x n_particles), m
  Eigen::Matrix3Xd v;  // particle velocities (3 x n_particles), m/s

  // Balls in the scene (n_balls = throws that have happened); ball b is model.throws[b].
  Eigen::Matrix3Xd bx;  // ball centres (3 x n_balls), m
  Eigen::Matrix3Xd bv;  // ball velocities (3 x n_balls), m/s
  Eigen::Matrix4Xd bq;  // ball orientations, unit quaternions (w, x, y, z) (4 x n_balls)
  Eigen::Matrix3Xd bw;  // ball angular velocities (3 x n_balls), rad/s

  Eigen::Index n_particles() const { return x.cols(); }
  Eigen::Index n_balls() const { return bx.cols(); }
};

// The time derivative of the ODE part of a State, same shapes as State.
struct Rate {
  Eigen::Matrix3Xd x, v;        // dx/dt, dv/dt of particles
  Eigen::Matrix3Xd bx, bv, bw;  // of balls
  Eigen::Matrix4Xd bq;
  void resize_like(const State& s);
};

// The state at t = 0: the net at rest where the scene put it, no balls yet.
State initial_state(const Model& model);

// out = base + h * k (time and counters copied from base).
void add_scaled(State& out, const State& base, double h, const Rate& k);

// Appends ball b = model.throws[state.n_balls()] to the state.
void spawn_ball(const Model& model, State& state);

// q += h * dq/dt with dq/dt = 1/2 (0, w) q, from the current angular velocities.
void rotate_orientations(State& state, double h);

// dq/dt = 1/2 (0, w) q for one ball, quaternions stored as (w, x, y, z).
inline Eigen::Vector4d quaternion_rate(const Eigen::Vector4d& q, const Eigen::Vector3d& w) {
  Eigen::Vector4d r;
  r << -0.5 * w.dot(q.tail<3>()), 0.5 * (q[0] * w + w.cross(q.tail<3>()));
  return r;
}

// Renormalises the ball quaternions (after an integrator has moved them).
void normalize_orientations(State& state);

// A 64-bit FNV-1a hash of the state's bits: time, particles and balls.
std::uint64_t state_hash(const State& state);

}  // namespace swish
