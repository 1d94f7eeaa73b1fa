#pragma once
// The local-global step's global matrix (Liu et al. 2013), over the net's free
// knots: A = M + h c I + h L_kd + h^2 L_ks, with L_k the net's graph Laplacian
// weighted by each spring's own constant (its kind's), and c the linear drag
// on every body. It depends only on the masses, the constants, the topology
// and h, so it is factored once (sparse LDL^T) and each solve is a pair of
// triangular solves. One factorisation serves x, y and z. Pinned knots are
// left out: their rows and columns move to the right-hand side.
//
// Two factorisers: CHOLMOD's simplicial LDL^T (SuiteSparse), the default,
// and Eigen's SimplicialLDLT with a three-column solve of swish's own. Both
// use an AMD ordering; CHOLMOD's solve is the faster (a quarter at 64 x 64,
// a sixth at 128 x 128: bench/global-solve-issue14-session10-*), so it runs.

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <cstdint>
#include <memory>
#include <vector>

#include "engine/effects/effect.hpp"
#include "engine/model.hpp"

namespace swish {

// What the matrix was built from: a new step or new constants rebuild it.
struct GlobalMatrixKey {
  double h = 0.0;
  std::array<double, kSpringKinds> ks{}, kd{};
  double drag = 0.0;
  std::size_t knots = 0, springs = 0, pinned = 0;
  bool operator==(const GlobalMatrixKey&) const = default;
};

enum class Factoriser { kCholmod, kEigen };

class GlobalMatrix {
 public:
  struct Factor;  // the factorisation, behind one interface (global_matrix.cpp)

  explicit GlobalMatrix(Factoriser f = Factoriser::kCholmod);
  ~GlobalMatrix();
  GlobalMatrix(GlobalMatrix&&) noexcept;
  GlobalMatrix& operator=(GlobalMatrix&&) noexcept;
  GlobalMatrix(const GlobalMatrix&) = delete;
  GlobalMatrix& operator=(const GlobalMatrix&) = delete;

  // Builds and factors A for (m, h, terms) unless it already has (true when it did).
  bool prepare(const Model& m, double h, const LinearTerms& terms);
  // Solves A X = B in place; B is n_free x 3 (x, y and z as columns), the
  // three columns through the factor together.
  void solve(Eigen::Matrix<double, Eigen::Dynamic, 3>& b) const;
  // The same one column at a time (for tests: Eigen's factoriser gives the
  // same bits either way).
  void solve_by_columns(Eigen::Matrix<double, Eigen::Dynamic, 3>& b) const;
  // Knot p's row in the system, or -1 for a pinned knot (n_particles).
  const std::vector<std::int32_t>& row_of() const { return row_of_; }
  // The knot of each row (n_free).
  const std::vector<std::int32_t>& knot_of() const { return knot_of_; }
  // Solves A x = b in place for one column (n_free).
  void solve_one(Eigen::VectorXd& b) const;
  // Nonzeros of the factor L (for reports and benchmarks).
  Eigen::Index factor_nonzeros() const;
  // Factorisations so far.
  int factorisations() const { return factorisations_; }

 private:
  GlobalMatrixKey key_;
  bool built_ = false;
  int factorisations_ = 0;
  std::vector<std::int32_t> row_of_, knot_of_;
  std::unique_ptr<Factor> factor_;
};

}  // namespace swish
