// scenes/hoop.toml's shots, one ball a run, seeded at points about the rim:
// each ball scores (down through the ring) or misses, and none passes
// through the rim, the backboard or the net, under implicit Euler and
// local-global, at dt 1 ms and at a film's 1/60 s.

#include <gtest/gtest.h>

#include <cmath>

#include "engine/contacts/net_passage.hpp"
#include "engine/geometry.hpp"
#include "engine/simulation.hpp"
#include "engine/state.hpp"
#include "scene/scene_loader.hpp"

namespace swish {
namespace {

const std::string kHoop = std::string(SWISH_SOURCE_DIR) + "/scenes/hoop.toml";

struct Tally {
  int scored = 0, missed = 0;
};

// The deepest a ball got into an obstacle or the rim's rod, and whether it
// came down through the ring.
struct Flight {
  double deepest_m = 0.0;  // positive: into it
  bool scored = false;
  std::size_t passages = 0;
};

Flight fly(const Scene& sc, double seconds) {
  const Model& m = sc.model;
  State s = initial_state(m);
  Simulation sim(m, s);
  PassageWatch watch(m);
  watch.look(s);
  Flight f;
  Eigen::Vector3d before = Eigen::Vector3d::Constant(1e9);
  const Eigen::Vector3d rim(0.0, 3.05, 0.0);
  const double ring = 0.2285;  // inside the rod
  while (s.t_s < seconds - 0.5 * m.dt_s) {
    sim.step(s);
    watch.look(s);
    if (s.bx.cols() == 0) continue;
    const Eigen::Vector3d c = s.bx.col(0);
    const double r = m.throws[0].radius_m;
    for (const Obstacle& o : m.obstacles) {
      SurfacePoint sp;
      if (nearest_surface(o, c, r, &sp)) f.deepest_m = std::max(f.deepest_m, r - sp.distance);
    }
    for (const Capsule& cap : m.capsules) {
      const Eigen::Vector3d p = cap.a + closest_on_segment(cap.a, cap.b, c) * (cap.b - cap.a);
      f.deepest_m = std::max(f.deepest_m, r + cap.radius_m - (c - p).norm());
    }
    // Down through the rim's plane inside the ring (the centre's way).
    if (before.y() >= rim.y() && c.y() < rim.y()) {
      const double u = (before.y() - rim.y()) / (before.y() - c.y());
      const Eigen::Vector3d at = before + u * (c - before);
      if (std::hypot(at.x() - rim.x(), at.z() - rim.z()) < ring) f.scored = true;
    }
    before = c;
  }
  f.passages = watch.all().size();
  return f;
}

class HoopShots : public ::testing::TestWithParam<std::tuple<const char*, double>> {};

TEST_P(HoopShots, EachScoresOrMissesAndNonePassesThroughAnything) {
  const auto [integrator, dt] = GetParam();
  Tally tally;
  std::ostringstream dt_text;
  dt_text.precision(17);
  dt_text << dt;
  const std::vector<std::string> run = {std::string("simulation.integrator=") + integrator,
                                        "simulation.dt_s=" + dt_text.str(), "thrower.count=1", "thrower.first_s=0.0",
                                        "thrower.target_spread_m=0.3"};
  // The net settles once (the throws do not change how); each shot starts
  // from there.
  std::vector<std::string> settle = run;
  settle.push_back("simulation.settle_s=0.5");
  const Scene settled = load_scene(kHoop, settle);
  for (int seed = 1; seed <= 100; ++seed) {
    std::vector<std::string> shot = run;
    shot.push_back("simulation.settle_s=0");
    shot.push_back("thrower.seed=" + std::to_string(seed));
    Scene sc = load_scene(kHoop, shot);
    sc.model.rest_position_m = settled.model.rest_position_m;
    sc.model.start_velocity_m_s = settled.model.start_velocity_m_s;
    const Flight f = fly(sc, 1.5);
    SCOPED_TRACE("seed " + std::to_string(seed));
    EXPECT_EQ(f.passages, 0u) << "through the net";
    // Into the board, the bracket, the pole or the rim by at most the
    // contact's tolerance (a step's overlap the contact then pushes out).
    EXPECT_LT(f.deepest_m, 0.02) << "into the rim or the backboard";
    (f.scored ? tally.scored : tally.missed)++;
  }
  std::cout << integrator << " dt " << dt << ": " << tally.scored << " scored, " << tally.missed << " missed\n";
  EXPECT_GT(tally.scored, 10);
  EXPECT_GT(tally.missed, 10);
}

INSTANTIATE_TEST_SUITE_P(Suite, HoopShots,
                         ::testing::Combine(::testing::Values("implicit_euler", "local_global"),
                                            ::testing::Values(0.001, 1.0 / 60.0)),
                         [](const ::testing::TestParamInfo<std::tuple<const char*, double>>& p) {
                           return std::string(std::get<0>(p.param)) + (std::get<1>(p.param) < 0.01 ? "_1ms" : "_60fps");
                         });

}  // namespace
}  // namespace swish
