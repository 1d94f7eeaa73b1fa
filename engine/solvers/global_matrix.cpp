#include "engine/solvers/global_matrix.hpp"

#include <stdexcept>

namespace swish {

namespace {

GlobalMatrixKey key_of(const Model& m, double h, const LinearTerms& terms) {
  GlobalMatrixKey k;
  k.h = h;
  k.ks = terms.stiffness_n_m;
  k.kd = terms.damper_n_s_m;
  k.drag = terms.drag_n_s_m;
  k.knots = m.n_particles();
  k.springs = m.n_springs();
  k.pinned = m.n_pinned();
  return k;
}

}  // namespace

bool GlobalMatrix::prepare(const Model& m, double h, const LinearTerms& terms) {
  const GlobalMatrixKey key = key_of(m, h, terms);
  if (built_ && key == key_) return false;
  const auto n = static_cast<std::int32_t>(m.n_particles());
  row_of_.assign(static_cast<std::size_t>(n), -1);
  knot_of_.clear();
  for (std::int32_t p = 0; p < n; ++p)
    if (!m.pinned[static_cast<std::size_t>(p)]) {
      row_of_[static_cast<std::size_t>(p)] = static_cast<std::int32_t>(knot_of_.size());
      knot_of_.push_back(p);
    }
  const auto rows = static_cast<Eigen::Index>(knot_of_.size());
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(static_cast<std::size_t>(rows) + 4 * m.n_springs());
  for (Eigen::Index r = 0; r < rows; ++r)
    entries.emplace_back(r, r, m.mass_kg[knot_of_[static_cast<std::size_t>(r)]] + h * terms.drag_n_s_m);
  for (int kind = 0; kind < kSpringKinds; ++kind) {
    const SpringSet& set = m.springs[static_cast<std::size_t>(kind)];
    const double w = h * terms.damper_n_s_m[static_cast<std::size_t>(kind)] +
                     h * h * terms.stiffness_n_m[static_cast<std::size_t>(kind)];
    if (w == 0.0) continue;
    for (std::size_t k = 0; k < set.size(); ++k) {
      const std::int32_t ri = row_of_[static_cast<std::size_t>(set.i[k])];
      const std::int32_t rj = row_of_[static_cast<std::size_t>(set.j[k])];
      if (ri >= 0) entries.emplace_back(ri, ri, w);
      if (rj >= 0) entries.emplace_back(rj, rj, w);
      if (ri >= 0 && rj >= 0) {
        entries.emplace_back(ri, rj, -w);
        entries.emplace_back(rj, ri, -w);
      }
    }
  }
  Eigen::SparseMatrix<double> a(rows, rows);
  a.setFromTriplets(entries.begin(), entries.end());
  ldlt_.compute(a);
  if (ldlt_.info() != Eigen::Success)
    throw std::runtime_error("local_global: the global matrix M + h^2 L could not be factored");
  key_ = key;
  built_ = true;
  ++factorisations_;
  return true;
}

void GlobalMatrix::solve_by_columns(Eigen::Matrix<double, Eigen::Dynamic, 3>& b) const { b = ldlt_.solve(b); }

void GlobalMatrix::solve(Eigen::Matrix<double, Eigen::Dynamic, 3>& b) const {
  // x = P^T L^-T D^-1 L^-1 P b, L unit lower (stored by columns, without its diagonal).
  const auto& l = ldlt_.matrixL().nestedExpression();
  const Eigen::Index n = b.rows();
  const auto& perm = ldlt_.permutationP().indices();
  work_.resize(static_cast<std::size_t>(3 * n));
  double* x = work_.data();
  for (Eigen::Index i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c) x[3 * perm[i] + c] = b(i, c);
  const int* outer = l.outerIndexPtr();
  const int* inner = l.innerIndexPtr();
  const double* value = l.valuePtr();
  for (Eigen::Index j = 0; j < n; ++j) {
    const double x0 = x[3 * j], x1 = x[3 * j + 1], x2 = x[3 * j + 2];
    for (int p = outer[j]; p < outer[j + 1]; ++p) {
      double* xi = x + 3 * inner[p];
      xi[0] -= value[p] * x0;
      xi[1] -= value[p] * x1;
      xi[2] -= value[p] * x2;
    }
  }
  const auto& d = ldlt_.vectorD();
  for (Eigen::Index j = 0; j < n; ++j) {
    const double inv = 1.0 / d[j];
    for (int c = 0; c < 3; ++c) x[3 * j + c] = x[3 * j + c] * inv;
  }
  for (Eigen::Index j = n - 1; j >= 0; --j) {
    double s0 = x[3 * j], s1 = x[3 * j + 1], s2 = x[3 * j + 2];
    for (int p = outer[j]; p < outer[j + 1]; ++p) {
      const double* xi = x + 3 * inner[p];
      s0 -= value[p] * xi[0];
      s1 -= value[p] * xi[1];
      s2 -= value[p] * xi[2];
    }
    x[3 * j] = s0;
    x[3 * j + 1] = s1;
    x[3 * j + 2] = s2;
  }
  for (Eigen::Index i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c) b(i, c) = x[3 * perm[i] + c];
}

void GlobalMatrix::solve_one(Eigen::VectorXd& b) const { b = ldlt_.solve(b); }

Eigen::Index GlobalMatrix::factor_nonzeros() const {
  return built_ ? ldlt_.matrixL().nestedExpression().nonZeros() : 0;
}

}  // namespace swish
