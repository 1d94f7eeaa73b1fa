#include "engine/solvers/global_matrix.hpp"

#include <Eigen/CholmodSupport>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <stdexcept>

#include "engine/parallel.hpp"

namespace swish {

using B3 = Eigen::Matrix<double, Eigen::Dynamic, 3>;
using Sparse = Eigen::SparseMatrix<double>;

// A factorisation of A behind one interface, so the two factorisers can be
// measured against each other in one build.
struct GlobalMatrix::Factor {
  virtual ~Factor() = default;
  virtual bool compute(const Sparse& a) = 0;
  virtual void solve(B3& b) = 0;
  virtual void solve_one(Eigen::VectorXd& b) = 0;
  virtual Eigen::Index nonzeros() const = 0;
};

namespace {

// Eigen's CHOLMOD wrapper with its factor in reach, for solves of our own.
class CholmodLdlt : public Eigen::CholmodSimplicialLDLT<Sparse> {
 public:
  cholmod_factor* factor() const { return m_cholmodFactor; }
};

// One thread's CHOLMOD solve: its own Common and reused workspace.
class CholmodSolver {
 public:
  CholmodSolver() {
    cholmod_start(&common_);
    common_.print = 0;
  }
  ~CholmodSolver() {
    for (cholmod_dense** d : {&x_, &y_, &e_})
      if (*d != nullptr) cholmod_free_dense(d, &common_);
    cholmod_finish(&common_);
  }
  CholmodSolver(const CholmodSolver&) = delete;
  CholmodSolver& operator=(const CholmodSolver&) = delete;

  // Solves A x = b in place for `cols` columns of n rows at b (column-major).
  bool solve(cholmod_factor* l, double* b, std::size_t n, std::size_t cols) {
    cholmod_dense view{};
    view.nrow = n;
    view.ncol = cols;
    view.nzmax = n * cols;
    view.d = n;
    view.x = b;
    view.xtype = CHOLMOD_REAL;
    view.dtype = CHOLMOD_DOUBLE;
    if (!cholmod_solve2(CHOLMOD_A, l, &view, nullptr, &x_, nullptr, &y_, &e_, &common_)) return false;
    const auto* x = static_cast<const double*>(x_->x);
    for (std::size_t c = 0; c < cols; ++c) std::copy(x + c * x_->d, x + c * x_->d + n, b + c * n);
    return true;
  }

 private:
  cholmod_common common_{};
  cholmod_dense *x_ = nullptr, *y_ = nullptr, *e_ = nullptr;
};

// CHOLMOD's simplicial LDL^T, silent (failures are reported by compute).
// With two threads or more, x and y are solved on one and z on another:
// CHOLMOD takes each column through the same operations however many are
// solved together, so the bits do not depend on the thread count.
class CholmodFactor final : public GlobalMatrix::Factor {
 public:
  CholmodFactor() { ldlt_.cholmod().print = 0; }
  bool compute(const Sparse& a) override {
    ldlt_.compute(a);
    nonzeros_ = static_cast<Eigen::Index>(ldlt_.cholmod().lnz);
    return ldlt_.info() == Eigen::Success;
  }
  void solve(B3& b) override;
  void solve_one(Eigen::VectorXd& b) override { b = ldlt_.solve(b).eval(); }
  Eigen::Index nonzeros() const override { return nonzeros_; }

 private:
  // Below this many rows the three columns are solved on one thread.
  static constexpr Eigen::Index kParallelRows = 1024;
  CholmodLdlt ldlt_;
  Eigen::Index nonzeros_ = 0;  // of L, from CHOLMOD's analysis
  CholmodSolver solvers_[2];
};

void CholmodFactor::solve(B3& b) {
  const auto n = static_cast<std::size_t>(b.rows());
  bool ok = true;
  if (thread_count() > 1 && b.rows() >= kParallelRows) {
    bool ok1 = true;
    parallel_team(true, [&](Team& team) {
      if (team.part() == 0) ok = solvers_[0].solve(ldlt_.factor(), b.data(), n, 2);
      if (team.part() == 1) ok1 = solvers_[1].solve(ldlt_.factor(), b.data() + 2 * n, n, 1);
    });
    ok = ok && ok1;
  } else {
    ok = solvers_[0].solve(ldlt_.factor(), b.data(), n, 3);
  }
  if (!ok) throw std::runtime_error("local_global: CHOLMOD could not solve with the global matrix");
}

// Eigen's SimplicialLDLT, its three columns solved together: x = P^T L^-T
// D^-1 L^-1 P b, L unit lower (by columns, without its diagonal), each entry
// of L read once for x, y and z, in the order Eigen's own solve takes them
// one by one (so the bits are Eigen's).
class EigenFactor final : public GlobalMatrix::Factor {
 public:
  bool compute(const Sparse& a) override {
    ldlt_.compute(a);
    return ldlt_.info() == Eigen::Success;
  }
  void solve(B3& b) override;
  void solve_one(Eigen::VectorXd& b) override { b = ldlt_.solve(b).eval(); }
  Eigen::Index nonzeros() const override { return ldlt_.matrixL().nestedExpression().nonZeros(); }

 private:
  Eigen::SimplicialLDLT<Sparse> ldlt_;
  std::vector<double> work_;  // the three columns interleaved, permuted (n_free x 3)
};

void EigenFactor::solve(B3& b) {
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
  Sparse a(rows, rows);
  a.setFromTriplets(entries.begin(), entries.end());
  // A net of pinned knots only (or none: balls alone) has nothing to factor.
  if (rows > 0 && !factor_->compute(a))
    throw std::runtime_error("local_global: the global matrix M + h^2 L could not be factored");
  key_ = key;
  built_ = true;
  ++factorisations_;
  return true;
}

GlobalMatrix::GlobalMatrix(Factoriser f)
    : factor_(f == Factoriser::kCholmod ? std::unique_ptr<Factor>(std::make_unique<CholmodFactor>())
                                        : std::unique_ptr<Factor>(std::make_unique<EigenFactor>())) {}
GlobalMatrix::~GlobalMatrix() = default;
GlobalMatrix::GlobalMatrix(GlobalMatrix&&) noexcept = default;
GlobalMatrix& GlobalMatrix::operator=(GlobalMatrix&&) noexcept = default;

void GlobalMatrix::solve(B3& b) const {
  if (b.rows() > 0) factor_->solve(b);
}

void GlobalMatrix::solve_by_columns(B3& b) const {
  Eigen::VectorXd column;
  for (int c = 0; c < 3; ++c) {
    column = b.col(c);
    solve_one(column);
    b.col(c) = column;
  }
}

void GlobalMatrix::solve_one(Eigen::VectorXd& b) const {
  if (b.size() > 0) factor_->solve_one(b);
}

Eigen::Index GlobalMatrix::factor_nonzeros() const { return built_ && !knot_of_.empty() ? factor_->nonzeros() : 0; }

}  // namespace swish
