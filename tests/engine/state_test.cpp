// The State: the start is the net at rest; a stage is base + h k; a thrown
// ball enters as its throw says; orientations turn as the spin says; the
// hash sees every bit.

#include "engine/state.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "tests/engine/test_models.hpp"

namespace swish {
namespace {

TEST(State, StartsWithTheNetAtRestAndNoBall) {
  Eigen::Matrix3Xd x(3, 2);
  x << 0, 1, 2, 3, 4, 5;
  Throw t;
  Model m = test::particles(x, 1.0, {});
  m.throws = {t};
  const State s = initial_state(m);
  EXPECT_EQ(s.x, x);
  EXPECT_EQ(s.v.cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(s.n_balls(), 0);
  EXPECT_EQ(s.t_s, 0.0);
}

TEST(State, AStageIsTheBasePlusHTimesTheRate) {
  Model m = test::particles(Eigen::Matrix3Xd::Random(3, 3), 1.0, {});
  State base = initial_state(m);
  base.v.setRandom();
  base.t_s = 0.5;
  Rate k;
  k.resize_like(base);
  k.x.setRandom();
  k.v.setRandom();
  State out;
  add_scaled(out, base, 0.01, k);
  EXPECT_EQ(out.x, base.x + 0.01 * k.x);
  EXPECT_EQ(out.v, base.v + 0.01 * k.v);
  EXPECT_EQ(out.t_s, base.t_s);
}

TEST(State, AThrownBallEntersAsItsThrowSays) {
  Throw a, b;
  a.position_m = {1, 2, 3};
  b.position_m = {4, 5, 6};
  b.velocity_m_s = {0, -1, 0};
  b.spin_rad_s = {0, 0, 7};
  Model m = test::balls_only({a, b}, {});
  State s = initial_state(m);
  spawn_ball(m, s);
  spawn_ball(m, s);
  ASSERT_EQ(s.n_balls(), 2);
  EXPECT_EQ(s.bx.col(1), b.position_m);
  EXPECT_EQ(s.bv.col(1), b.velocity_m_s);
  EXPECT_EQ(s.bw.col(1), b.spin_rad_s);
  EXPECT_EQ(s.bq.col(1), Eigen::Vector4d(1, 0, 0, 0));
}

// A spin w about z for time T turns the ball by w T: q = (cos(w T / 2), 0,
// 0, sin(w T / 2)), to first order in the step.
TEST(State, OrientationsTurnAsTheSpinSays) {
  Throw t;
  t.spin_rad_s = {0, 0, 3};
  Model m = test::balls_only({t}, {});
  State s = initial_state(m);
  spawn_ball(m, s);
  const int n = 20000;
  const double T = 1.0, h = T / n;
  for (int k = 0; k < n; ++k) {
    rotate_orientations(s, h);
    normalize_orientations(s);
  }
  EXPECT_NEAR(s.bq(0, 0), std::cos(1.5), 1e-4);
  EXPECT_NEAR(s.bq(3, 0), std::sin(1.5), 1e-4);
  EXPECT_NEAR(s.bq.col(0).norm(), 1.0, 1e-15);
}

TEST(State, TheHashSeesEveryBit) {
  Model m = test::particles(Eigen::Matrix3Xd::Random(3, 4), 1.0, {});
  const State s = initial_state(m);
  const std::uint64_t h = state_hash(s);
  EXPECT_EQ(state_hash(State(s)), h);
  for (int bit : {0, 17, 51, 63}) {
    State t = s;
    std::uint64_t u;
    std::memcpy(&u, &t.x(1, 2), 8);
    u ^= std::uint64_t{1} << bit;
    std::memcpy(&t.x(1, 2), &u, 8);
    EXPECT_NE(state_hash(t), h) << "bit " << bit;
  }
  State later = s;
  later.t_s = 1e-300;
  EXPECT_NE(state_hash(later), h);
}

}  // namespace
}  // namespace swish
