#pragma once
// Ball-net contacts held inside the local-global step's global solve. The
// global matrix A is constant, so a contact cannot enter it; instead the
// contacts' normal forces are solved for through A's own compliance: a force
// lambda_j along n_j on knot j moves every knot by h^2 A^{-1} e_j lambda_j n_j
// (the same column serves x, y and z) and the ball by -h^2 lambda_j n_j / m_b.
// Keeping each held knot on its ball's surface, n_k . (x_k - c) >= r with
// lambda >= 0 and one of the two zero, is then a small dense complementarity
// problem over the contacts (W lambda + gap >= 0), solved by projected
// Gauss-Seidel. The columns A^{-1} e_j are cached per knot until A changes.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "engine/model.hpp"
#include "engine/solvers/global_matrix.hpp"
#include "engine/state.hpp"

namespace swish {

// A ball as the holds see it over one step.
struct HeldBall {
  Eigen::Vector3d at;    // its centre at the step's end were the net not there (semi-implicit Euler)
  Eigen::Vector3d from;  // its centre at the step's start
  double radius_m = 0.0;
  double mass_kg = 1.0;
};

// One contact: a point p = sum_k w_k x_k of the net (a knot, a string's
// point or a cell's), as the collision stage finds them at the step's start
// (net_contacts.hpp), its ball and the normal from the ball towards p there.
struct Hold {
  std::int32_t ball = 0;
  int n = 1;
  std::array<std::int32_t, 3> row{};  // the knots' rows in A (-1: pinned, it does not move)
  std::array<double, 3> w{};
  std::array<const Eigen::VectorXd*, 3> column{};  // A^{-1} e_row per knot (null when pinned)
  Eigen::Vector3d normal = -Eigen::Vector3d::UnitY();
  Eigen::Vector3d fixed = Eigen::Vector3d::Zero();  // the pinned knots' share of p
};

struct GlobalHolds {
  std::vector<Hold> holds;
  std::vector<double> lambda;                               // per hold: the normal force times h^2 (kg m)
  Eigen::MatrixXd w;                                        // W_kj = (G_kj + [same ball] / m_b) n_k . n_j, G = A^{-1}
  std::unordered_map<std::int32_t, Eigen::VectorXd> cache;  // A^{-1} e_row by row
  int cache_of = -1;                                        // the factorisation the cache belongs to
  bool empty() const { return holds.empty(); }
  void clear() {
    holds.clear();
    lambda.clear();
  }
};

// Chooses the step's contacts: the knots, strings and cells the balls touch
// at s or can reach in the step, at the speeds where the net's own solve
// (x_rows: A's rows, n_free x 3) and the balls' coasting take them; builds W.
void choose_holds(const Model& m, const State& s, double h, double longest_m, const GlobalMatrix& a,
                  const Eigen::Matrix<double, Eigen::Dynamic, 3>& x_rows, const std::vector<HeldBall>& balls,
                  GlobalHolds& holds);

// Adds to a global solution x_rows the held knots' contact forces' motion,
// solving for the forces that keep the held knots outside their balls.
void apply_holds(const std::vector<HeldBall>& balls, GlobalHolds& holds,
                 Eigen::Matrix<double, Eigen::Dynamic, 3>& x_rows);

// Where the holds' last forces put each ball: its coasting centre moved by
// -sum lambda n / m_b (3 x n_balls).
Eigen::Matrix3Xd held_ball_centres(const std::vector<HeldBall>& balls, const GlobalHolds& holds);

// The least gap over the holds between the net's points at x_rows and the
// balls' centres (3 x n_balls), m: negative where a point is inside its ball.
double least_hold_gap(const std::vector<HeldBall>& balls, const GlobalHolds& holds,
                      const Eigen::Matrix<double, Eigen::Dynamic, 3>& x_rows, const Eigen::Matrix3Xd& centres);

// Each ball's push from the net over the step, N s (3 x n_balls), given h.
Eigen::Matrix3Xd hold_impulses(const GlobalHolds& holds, std::size_t n_balls, double h);

}  // namespace swish
