// The whole step on real scenes: work per effect, the basket catching a ball
// under every integrator, the thrower (determinism whatever the thread
// count: parallel_test.cpp).

#include "engine/simulation.hpp"

#include <gtest/gtest.h>

#include "engine/thrower.hpp"
#include "scene/scene_loader.hpp"
#include "tests/engine/test_models.hpp"

namespace swish {
namespace {

const std::string kScenes = std::string(SWISH_SOURCE_DIR) + "/scenes/";

TEST(Simulation, AbsentEffectsDoNoWork) {
  // No balls: no collision work at all, though the effects are on.
  const Scene sc = load_scene(kScenes + "basket.toml", {"thrower.count=0"});
  State s = initial_state(sc.model);
  Simulation sim(sc.model, s);
  sim.run_until(s, 0.1);
  const Profile& p = sim.profile();
  for (Effect e : {Effect::kBallGround, Effect::kBallBall, Effect::kBallNet, Effect::kBallFrame})
    EXPECT_EQ(p.of(e), 0) << effect_name(e);
  EXPECT_EQ(p.contacts, 0);
  EXPECT_GT(p.of(Effect::kSprings), 0);
  EXPECT_EQ(p.of(Effect::kAirDrag), 0);  // off in the scene

  // With a ball, the same effects do work.
  const Scene with = load_scene(kScenes + "basket.toml", {"thrower.count=1"});
  State s2 = initial_state(with.model);
  Simulation sim2(with.model, s2);
  sim2.run_until(s2, 0.1);
  EXPECT_GT(sim2.profile().of(Effect::kBallNet), 0);

  // Springs off: the spring effect does nothing either.
  const Scene off = load_scene(kScenes + "basket.toml", {"effects.springs=false", "thrower.count=0"});
  State s3 = initial_state(off.model);
  Simulation sim3(off.model, s3);
  sim3.run_until(s3, 0.01);
  EXPECT_EQ(sim3.profile().of(Effect::kSprings), 0);
  EXPECT_GT(sim3.profile().of(Effect::kDampers), 0);
}

class BasketCatches : public ::testing::TestWithParam<Integrator> {};

// A ball thrown into the reference basket (by the reference's rule, a = 5,
// b = 9, c = 2) comes to rest inside it.
TEST_P(BasketCatches, ABallThrownIn) {
  const Scene sc = load_scene(kScenes + "basket.toml",
                              {"thrower.count=0", std::string("simulation.integrator=") + integrator_name(GetParam()),
                               "throws=[{position_m=[7.0, 10.0, 4.0], velocity_m_s=[-24.0, -38.0, -12.0]}]"});
  State s = initial_state(sc.model);
  Simulation sim(sc.model, s);
  sim.run_until(s, 10.0);
  ASSERT_EQ(s.n_balls(), 1);
  const Eigen::Vector3d c = s.bx.col(0);
  // Inside the box (x, z within the walls, below the rim, above the ground).
  EXPECT_GT(c.x(), 0.889);
  EXPECT_LT(c.x(), 2.889);
  EXPECT_GT(c.z(), 0.889);
  EXPECT_LT(c.z(), 2.889);
  EXPECT_LT(c.y(), 2.5);
  EXPECT_GT(c.y(), sc.model.ground_y_m + 0.3);
  EXPECT_LT(s.bv.col(0).norm(), 0.05) << "still moving";
}

INSTANTIATE_TEST_SUITE_P(All, BasketCatches, ::testing::ValuesIn(test::all_integrators()),
                         [](const ::testing::TestParamInfo<Integrator>& p) {
                           return std::string(integrator_name(p.param));
                         });

TEST(Thrower, SameSeedSameThrowsAndTheReferenceRule) {
  ThrowerSpec spec;
  spec.rule = ThrowRule::kReference;
  spec.count = 50;
  const auto a = seeded_throws(spec), b = seeded_throws(spec);
  ASSERT_EQ(a.size(), 50u);
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].position_m, b[k].position_m);
    const Eigen::Vector3d off = a[k].position_m - spec.aim_m;
    EXPECT_TRUE(off.x() >= 5 && off.x() <= 9 && off.y() >= 5 && off.y() <= 9 && off.z() >= 0 && off.z() <= 4);
    EXPECT_EQ(off, off.array().round().matrix());
    EXPECT_EQ(a[k].velocity_m_s, (spec.aim_m - 2.0 * a[k].position_m) * 2.0);
    EXPECT_DOUBLE_EQ(a[k].time_s, static_cast<double>(k) * spec.interval_s);
  }
  spec.seed = 2;
  EXPECT_NE(seeded_throws(spec)[0].position_m, a[0].position_m);
}

}  // namespace
}  // namespace swish
