#pragma once
// A ball's contact with the net, as detection gives it and every consumer
// reads it (Box2D v3's manifold as the model): the collision stage's
// impulses (ball_net.cpp), implicit Euler's one-sided rows
// (implicit_holds.cpp) and local-global's complementarity problem
// (global_holds.cpp). The net side is a point p = sum_k w_k x_k of one knot,
// a string's two or a cell's three, so a consumer that moves the knots (the
// collision stage's impulses one after another) reads where p is now from
// the same weights; the normal, gap and approach are those at detection.

#include <Eigen/Core>
#include <array>
#include <cstdint>

namespace swish {

struct ContactRecord {
  std::int32_t ball = 0;
  int n = 1;  // knots: 1 (a knot), 2 (a string), 3 (a cell)
  std::array<std::int32_t, 3> knot{};
  std::array<double, 3> w{};                          // the point's weights on them
  Eigen::Vector3d point = Eigen::Vector3d::Zero();    // p at detection
  Eigen::Vector3d normal = Eigen::Vector3d::UnitY();  // from p to the ball's centre
  double gap_m = 0.0;                                 // distance less the radius (negative: sunk in)
  double approach_m_s = 0.0;                          // closing speed at detection, m/s (negative: parting)
  bool active = false;  // for a solve: touching, or closing within the step at the start's speeds
};

}  // namespace swish
