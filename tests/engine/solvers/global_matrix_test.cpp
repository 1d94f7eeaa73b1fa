// The local-global step's prefactored matrix (engine/solvers/global_matrix.cpp):
// its solve against the definition, A x = b, on a real net with pinned knots;
// the three-column solve bit for bit as Eigen's column-by-column one; and
// refactoring only when the step or the constants change; for both
// factorisers (CHOLMOD, the one in use, and Eigen's).

#include "engine/solvers/global_matrix.hpp"

#include <gtest/gtest.h>

#include <string>

#include "scene/scene_loader.hpp"

namespace swish {
namespace {

Model peer_net(int n) {
  return load_scene(std::string(SWISH_SOURCE_DIR) + "/scenes/peer_net.toml",
                    {"net.points=[" + std::to_string(n) + "," + std::to_string(n) + "]"})
      .model;
}

// (A x)_r = (m + h c) x_r + sum over r's springs of (h kd + h^2 ks) (x_r - x_o), x_o = 0 for pinned o.
Eigen::Matrix<double, Eigen::Dynamic, 3> apply(const Model& m, const GlobalMatrix& a, double h, const LinearTerms& t,
                                               const Eigen::Matrix<double, Eigen::Dynamic, 3>& x) {
  Eigen::Matrix<double, Eigen::Dynamic, 3> y(x.rows(), 3);
  for (Eigen::Index r = 0; r < x.rows(); ++r) {
    const std::int32_t p = a.knot_of()[static_cast<std::size_t>(r)];
    y.row(r) = (m.mass_kg[p] + h * t.drag_n_s_m) * x.row(r);
    for (int kind = 0; kind < kSpringKinds; ++kind) {
      const SpringSet& s = m.springs[static_cast<std::size_t>(kind)];
      const double w =
          h * t.damper_n_s_m[static_cast<std::size_t>(kind)] + h * h * t.stiffness_n_m[static_cast<std::size_t>(kind)];
      for (std::size_t k = 0; k < s.size(); ++k) {
        std::int32_t o = -1;
        if (s.i[k] == p)
          o = s.j[k];
        else if (s.j[k] == p)
          o = s.i[k];
        else
          continue;
        const std::int32_t ro = a.row_of()[static_cast<std::size_t>(o)];
        const Eigen::RowVector3d xo = ro >= 0 ? Eigen::RowVector3d(x.row(ro)) : Eigen::RowVector3d::Zero();
        y.row(r) += w * (x.row(r) - xo);
      }
    }
  }
  return y;
}

TEST(GlobalMatrix, BothFactorisersSolveTheDefinition) {
  const Model m = peer_net(16);
  const LinearTerms t = linear_terms(m);
  const double h = 1.0 / 60.0;
  for (Factoriser f : {Factoriser::kCholmod, Factoriser::kEigen}) {
    GlobalMatrix a(f);
    ASSERT_TRUE(a.prepare(m, h, t));
    EXPECT_EQ(a.knot_of().size(), m.n_particles() - m.n_pinned());
    const Eigen::Matrix<double, Eigen::Dynamic, 3> b =
        Eigen::Matrix<double, Eigen::Dynamic, 3>::Random(static_cast<Eigen::Index>(a.knot_of().size()), 3);
    Eigen::Matrix<double, Eigen::Dynamic, 3> x = b, by_columns = b;
    a.solve(x);
    a.solve_by_columns(by_columns);
    EXPECT_LT((apply(m, a, h, t, x) - b).norm(), 1e-9 * b.norm());
    EXPECT_LT((x - by_columns).norm(), 1e-12 * x.norm());
    if (f == Factoriser::kEigen) {
      EXPECT_EQ((x - by_columns).cwiseAbs().maxCoeff(), 0.0) << "the same operations in the same order";
    }
    EXPECT_GT(a.factor_nonzeros(), static_cast<Eigen::Index>(a.knot_of().size()));
  }
}

TEST(GlobalMatrix, FactorsAgainOnlyWhenTheStepOrTheConstantsChange) {
  Model m = peer_net(8);
  LinearTerms t = linear_terms(m);
  GlobalMatrix a;
  EXPECT_TRUE(a.prepare(m, 0.01, t));
  EXPECT_FALSE(a.prepare(m, 0.01, t));
  EXPECT_TRUE(a.prepare(m, 0.02, t));
  t.stiffness_n_m[0] *= 2.0;
  EXPECT_TRUE(a.prepare(m, 0.02, t));
  EXPECT_FALSE(a.prepare(m, 0.02, t));
  EXPECT_EQ(a.factorisations(), 3);
  EXPECT_GT(a.factor_nonzeros(), 0);
}

}  // namespace
}  // namespace swish
