// The Model: the force objects are exactly the effects the scene names, in
// the canonical order; every effect and integrator has a name of its own;
// finalize derives inverse masses and the spring adjacency.

#include "engine/model.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "engine/effects/effect.hpp"
#include "tests/engine/test_models.hpp"

namespace swish {
namespace {

TEST(Model, HoldsOnlyTheForceEffectsNamedInTheirCanonicalOrder) {
  Model m = test::particles(Eigen::Matrix3Xd::Zero(3, 1), 1.0, {});
  EXPECT_TRUE(m.forces.empty());
  m.set_effects({Effect::kWind, Effect::kBallBall, Effect::kGravity, Effect::kWind, Effect::kStrainLimit});
  EXPECT_TRUE(m.has(Effect::kWind));
  EXPECT_TRUE(m.has(Effect::kBallBall));
  EXPECT_FALSE(m.has(Effect::kSprings));
  // Ball-ball and strain limiting are not forces: two objects, gravity first.
  ASSERT_EQ(m.forces.size(), 2u);
  EXPECT_EQ(m.forces[0]->id(), Effect::kGravity);
  EXPECT_EQ(m.forces[1]->id(), Effect::kWind);
  m.set_effects({Effect::kSprings});
  ASSERT_EQ(m.forces.size(), 1u);
  EXPECT_FALSE(m.has(Effect::kWind));
}

TEST(Model, EveryEffectAndIntegratorHasANameOfItsOwn) {
  std::set<std::string> effects, integrators, labels;
  for (int e = 0; e < kEffectCount; ++e) effects.insert(effect_name(static_cast<Effect>(e)));
  for (int i = 0; i < kIntegratorCount; ++i) {
    integrators.insert(integrator_name(static_cast<Integrator>(i)));
    labels.insert(integrator_label(static_cast<Integrator>(i)));
  }
  EXPECT_EQ(effects.size(), std::size_t{kEffectCount});
  EXPECT_EQ(integrators.size(), std::size_t{kIntegratorCount});
  EXPECT_EQ(labels.size(), std::size_t{kIntegratorCount});
  EXPECT_EQ(effects.count(""), 0u);
  EXPECT_EQ(std::string(effect_name(Effect::kBallNet)), "ball_net");
  EXPECT_EQ(std::string(integrator_name(Integrator::kRK4)), "rk4");
}

// Three knots in a row, the first pinned, two springs: 0-1 and 1-2.
TEST(Model, FinalizeDerivesInverseMassesAndTheAdjacency) {
  Eigen::Matrix3Xd x = Eigen::Matrix3Xd::Zero(3, 3);
  x.row(0) << 0, 1, 2;
  Model m = test::particles(x, 0.25, {Effect::kSprings});
  m.pinned[0] = 1;
  m.springs[0].i = {0, 1};
  m.springs[0].j = {1, 2};
  m.springs[0].rest_m = {1.0, 1.0};
  m.finalize();
  EXPECT_EQ(m.inv_mass[0], 0.0);
  EXPECT_EQ(m.inv_mass[1], 4.0);
  EXPECT_EQ(m.n_springs(), 2u);
  EXPECT_EQ(m.n_pinned(), 1u);
  EXPECT_EQ(m.spring_i, (std::vector<std::int32_t>{0, 1}));
  EXPECT_EQ(m.spring_j, (std::vector<std::int32_t>{1, 2}));
  // Knot 1 is the j end of spring 0 and the i end of spring 1.
  ASSERT_EQ(m.adjacency_start, (std::vector<std::int32_t>{0, 1, 3, 4}));
  std::multiset<std::int32_t> at1(m.adjacency.begin() + 1, m.adjacency.begin() + 3);
  EXPECT_EQ(at1, (std::multiset<std::int32_t>{2 * 0 + 1, 2 * 1}));
  for (std::size_t a = 0; a < m.adjacency.size(); ++a) {
    const std::int32_t k = m.adjacency[a] / 2;
    const bool i_end = m.adjacency[a] % 2 == 0;
    EXPECT_EQ(m.adjacency_other[a],
              i_end ? m.spring_j[static_cast<std::size_t>(k)] : m.spring_i[static_cast<std::size_t>(k)]);
  }
}

}  // namespace
}  // namespace swish
