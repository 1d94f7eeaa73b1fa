#pragma once
// Ball-net contacts as implicit Euler solves them: every knot, string and
// cell a ball touches or can reach within the step (a speculative contact),
// each a point p = sum_k w_k x_k of one, two or three knots with a normal from
// p to the ball's centre. Found at the start of the step, solved with the
// step (implicit_euler.cpp), so that the net's tension answers the ball in
// the same solve that moves the net.

#include <Eigen/Core>
#include <array>
#include <vector>

#include "engine/model.hpp"
#include "engine/state.hpp"

namespace swish {

struct NetContact {
  std::int32_t ball = 0;
  int n = 1;  // knots: 1 (a knot), 2 (a string), 3 (a cell)
  std::array<std::int32_t, 3> knot{};
  std::array<double, 3> w{};                          // the point's weights on them
  Eigen::Vector3d normal = Eigen::Vector3d::UnitY();  // from the net point to the ball's centre
  double gap_m = 0.0;                                 // distance less the radius (negative: sunk in)
  double approach_m_s = 0.0;                          // closing speed at the start, m/s (negative: parting)
  bool active = false;                                // touching, or closing within the step at the start's speeds
};

// The longest string or cell edge at rest: the broad phase's reach.
double longest_net_edge(const Model& m);

// Appends to out the contacts of every ball with the net at state s for a
// step of h: features within radius + epsilon, or within what the ball and
// the point can close in the step at the start's speeds or at the speeds
// v_pred, bv_pred (the knots' and balls', predicted for the step's end: a net
// sprung back by its tension closes on a ball faster than it moved at the
// start). Those touching or closing at the start's speeds are active.
// A knot counts as itself; a string when its closest point lies strictly
// between its ends; a cell when its closest point lies off its corners (as
// the collision stage counts them). `longest` is longest_net_edge(m).
void find_net_contacts(const Model& m, const State& s, const Eigen::Matrix3Xd& v_pred, const Eigen::Matrix3Xd& bv_pred,
                       double h, double longest, std::vector<NetContact>& out);

}  // namespace swish
