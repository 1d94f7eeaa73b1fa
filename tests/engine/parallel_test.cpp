// The engine's thread pool: every index once, whatever the thread count, a
// team whose barrier orders its passes, and the whole step's bits the same
// whatever the thread count. Its own test program, so that CI's TSan stage
// builds and runs only this (.ci/run tsan).

#include "engine/parallel.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "engine/derivative.hpp"
#include "engine/simulation.hpp"
#include "scene/scene_loader.hpp"
#include "tests/engine/test_models.hpp"

namespace swish {
namespace {

const std::string kScenes = std::string(SWISH_SOURCE_DIR) + "/scenes/";

std::uint64_t run_hash(const Scene& sc, double seconds) { return test::hash_after(sc.model, seconds); }

TEST(Parallel, ForVisitsEveryIndexOnceWhateverTheThreadCount) {
  for (int threads : {1, 2, 3, 4}) {
    set_thread_count(threads);
    for (std::size_t n : {0u, 1u, 4095u, 4096u, 100000u}) {
      std::vector<int> seen(n, 0);
      parallel_for(n, [&](std::size_t b, std::size_t e) {
        for (std::size_t k = b; k < e; ++k) ++seen[k];
      });
      for (std::size_t k = 0; k < n; ++k) ASSERT_EQ(seen[k], 1) << "n " << n << ", threads " << threads;
    }
  }
  set_thread_count(2);
}

// Each pass reads what the previous pass wrote on other threads: without
// the barrier between them the sums would be wrong (and TSan would say so).
TEST(Parallel, TeamBarrierOrdersPasses) {
  for (int threads : {1, 2, 3}) {
    set_thread_count(threads);
    const std::size_t n = 10000;
    std::vector<double> a(n, 1.0), b(n, 0.0);
    parallel_team(true, [&](Team& team) {
      for (int pass = 0; pass < 20; ++pass) {
        std::vector<double>& from = pass % 2 ? b : a;
        std::vector<double>& to = pass % 2 ? a : b;
        for (std::size_t k = team.begin(n); k < team.end(n); ++k) to[k] = from[(k + 1) % n] + 1.0;
        team.barrier();
      }
    });
    for (std::size_t k = 0; k < n; ++k) ASSERT_EQ(a[k], 21.0) << "threads " << threads;
  }
  set_thread_count(2);
}

TEST(Simulation, SameSceneSameHash) {
  const Scene a = load_scene(kScenes + "basket.toml");
  const Scene b = load_scene(kScenes + "basket.toml");
  const std::uint64_t h = run_hash(a, 2.5);
  EXPECT_EQ(h, run_hash(b, 2.5));
  EXPECT_EQ(h, run_hash(a, 2.5));
  // And it is not a constant: another seed gives another state.
  EXPECT_NE(h, run_hash(load_scene(kScenes + "basket.toml", {"thrower.seed=2"}), 2.5));
}

// Whatever the thread count: the parallel loops write each value from one
// place in a fixed order. The nets are big enough to be split across threads.
TEST(Simulation, SameHashWhateverTheThreadCount) {
  for (const char* integ : {"symplectic_euler", "rk4", "implicit_euler"}) {
    const Scene sc =
        load_scene(kScenes + "cloth.toml",
                   {std::string("simulation.integrator=") + integ, "net.points=[48,48]", "effects.ball_net=true",
                    "effects.ball_spin=true", "throws=[{position_m=[0.1, 2.0, 0.0], velocity_m_s=[1.0, -5.0, 0.0]}]"});
    std::vector<std::uint64_t> hashes;
    for (int threads : {1, 2, 3}) {
      set_thread_count(threads);
      hashes.push_back(run_hash(sc, 0.4));
    }
    set_thread_count(2);
    EXPECT_EQ(hashes[0], hashes[1]) << integ;
    EXPECT_EQ(hashes[0], hashes[2]) << integ;
  }
}

// The knots' forces summed by each thread over its range of knots (nets of
// kParallelSprings springs and more) are bit for bit those of one pass over
// all knots, for every effect that acts on knots: a 64 x 64 cloth, moving at
// random, a third of it below the ground, with wind, dampers alone or
// springs alone, and the cell wind (summed all at once instead).
TEST(Simulation, KnotForcesByThreadRangeAreThoseOfOnePass) {
  const std::vector<std::vector<std::string>> variants = {
      {"effects.wind=true", "effects.net_ground=true"},
      {"effects.springs=false"},
      {"effects.dampers=false", "effects.air_drag=false"},
      {"effects.cell_wind=true"},
  };
  for (const auto& extra : variants) {
    std::vector<std::string> sets = {"net.points=[64,64]", "world.ground_y_m=0.5"};
    sets.insert(sets.end(), extra.begin(), extra.end());
    const Scene sc = load_scene(kScenes + "cloth.toml", sets);
    ASSERT_GE(sc.model.n_springs(), 8192u);
    State s = initial_state(sc.model);
    std::srand(7);
    s.x += 0.02 * Eigen::Matrix3Xd::Random(3, s.x.cols());
    s.v = Eigen::Matrix3Xd::Random(3, s.v.cols());
    std::vector<Eigen::Matrix3Xd> forces;
    std::vector<std::int64_t> springs_work;
    for (int threads : {1, 2, 3}) {
      set_thread_count(threads);
      ForceBuffers buf;
      Profile prof;
      accumulate_forces(sc.model, s, buf, prof);
      accumulate_forces(sc.model, s, buf, prof);  // again, with the buffers as a step leaves them
      forces.push_back(buf.f);
      springs_work.push_back(prof.of(Effect::kSprings) + prof.of(Effect::kDampers) + prof.of(Effect::kWind));
    }
    set_thread_count(2);
    const std::string what = extra[0];
    EXPECT_GT(forces[0].cwiseAbs().maxCoeff(), 0.0) << what;
    for (std::size_t k = 1; k < forces.size(); ++k) {
      EXPECT_EQ((forces[k] - forces[0]).cwiseAbs().maxCoeff(), 0.0) << what << ", " << k + 1 << " threads";
      EXPECT_EQ(springs_work[k], springs_work[0]) << what;
    }
  }
}

}  // namespace
}  // namespace swish
