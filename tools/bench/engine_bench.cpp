// Engine benchmarks: steps per second and knot-steps per second of the
// reference basket under each integrator, flat nets of growing size, and the
// peer net. Figures, not pass/fail: see bench/ for the committed results.
//
//   build/swish_bench [--benchmark_filter=Basket] [--benchmark_min_time=1]

#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>

#include "engine/derivative.hpp"
#include "engine/parallel.hpp"
#include "engine/simulation.hpp"
#include "engine/solvers/global_matrix.hpp"
#include "scene/scene_loader.hpp"

namespace swish {
namespace {

const std::string kScenes = std::string(SWISH_SOURCE_DIR) + "/scenes/";

// Steps a loaded scene: warm-up (so balls are in the net), then timed steps.
void run_scene(benchmark::State& st, const Scene& sc, double warmup_s) {
  State s = initial_state(sc.model);
  Simulation sim(sc.model, s);
  sim.run_until(s, warmup_s);
  const std::int64_t evals0 = sim.profile().derivative_evaluations;
  for (auto _ : st) sim.step(s);
  const auto evals = static_cast<double>(sim.profile().derivative_evaluations - evals0);
  // Cost per derivative evaluation, apart from the integrator's step.
  st.counters["evals/s"] = benchmark::Counter(evals, benchmark::Counter::kIsRate);
  st.counters["evals/step"] = evals / static_cast<double>(st.iterations());
  const double knots = static_cast<double>(sc.model.n_particles());
  st.counters["steps/s"] = benchmark::Counter(static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
  st.counters["knot-steps/s"] =
      benchmark::Counter(static_cast<double>(st.iterations()) * knots, benchmark::Counter::kIsRate);
  st.counters["knots"] = knots;
  if (sim.profile().cg_iterations)
    st.counters["cg/step"] = static_cast<double>(sim.profile().cg_iterations) / static_cast<double>(s.steps);
}

// The reference basket with one ball, under integrator range(0).
void Basket(benchmark::State& st) {
  const auto integ = static_cast<Integrator>(st.range(0));
  st.SetLabel(integrator_name(integ));
  const Scene sc = load_scene(kScenes + "basket.toml",
                              {"thrower.count=1", std::string("simulation.integrator=") + integrator_name(integ)});
  run_scene(st, sc, 1.0);
}
BENCHMARK(Basket)->DenseRange(0, kIntegratorCount - 1)->Unit(benchmark::kMicrosecond)->UseRealTime();

// The cloth (scenes/cloth.toml) at n x n knots, all three spring kinds, no
// balls, under integrator range(1).
void FlatNet(benchmark::State& st) {
  const auto n = st.range(0);
  const auto integ = static_cast<Integrator>(st.range(1));
  st.SetLabel(std::string(integrator_name(integ)) + " " + std::to_string(n) + "x" + std::to_string(n));
  const Scene sc =
      load_scene(kScenes + "cloth.toml", {"net.points=[" + std::to_string(n) + "," + std::to_string(n) + "]",
                                          std::string("simulation.integrator=") + integrator_name(integ)});
  run_scene(st, sc, 0.01);
}
BENCHMARK(FlatNet)
    ->ArgsProduct({{32, 64, 128}, benchmark::CreateDenseRange(0, kIntegratorCount - 1, 1)})
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();

// An n x n grid as an OBJ file in a temporary folder, its vertices in a
// scrambled order; quads, or each split into two triangles; at height y,
// spanning `size` metres, with a ripple of `ripple` metres.
std::string grid_obj(int n, bool triangles, double size, double y, double ripple) {
  const std::string path = "/tmp/swish_bench_grid_" + std::to_string(n) + (triangles ? "t" : "q") + ".obj";
  std::FILE* f = std::fopen(path.c_str(), "w");
  std::vector<int> slot(static_cast<std::size_t>(n) * n);
  for (std::size_t k = 0; k < slot.size(); ++k) slot[k] = static_cast<int>((k * 7919) % slot.size());
  std::vector<std::array<double, 3>> v(slot.size());
  for (int u = 0; u < n; ++u)
    for (int w = 0; w < n; ++w)
      v[static_cast<std::size_t>(slot[static_cast<std::size_t>(u * n + w)])] = {
          size * (u / double(n - 1) - 0.5), y + ripple * std::sin(0.7 * u) * std::cos(0.5 * w),
          size * (w / double(n - 1) - 0.5)};
  for (const auto& p : v) std::fprintf(f, "v %.9g %.9g %.9g\n", p[0], p[1], p[2]);
  auto at = [&](int u, int w) { return slot[static_cast<std::size_t>(u * n + w)] + 1; };
  for (int u = 0; u + 1 < n; ++u)
    for (int w = 0; w + 1 < n; ++w) {
      if (triangles) {
        std::fprintf(f, "f %d %d %d\nf %d %d %d\n", at(u, w), at(u + 1, w), at(u + 1, w + 1), at(u, w),
                     at(u + 1, w + 1), at(u, w + 1));
      } else {
        std::fprintf(f, "f %d %d %d %d\n", at(u, w), at(u + 1, w), at(u + 1, w + 1), at(u, w + 1));
      }
    }
  std::fclose(f);
  return path;
}

// The cloth at 71 x 71 knots (5,041) as range(0): 0 the flat net, 1 the
// same grid read from a quad OBJ (vertices scrambled), 2 a triangulated
// OBJ of it (a spring across each diagonal, a flap per triangle pair);
// under integrator range(1). The issue-34 target: 1 within 10 % of 0.
void MeshNet(benchmark::State& st) {
  const int kind = static_cast<int>(st.range(0));
  const auto integ = static_cast<Integrator>(st.range(1));
  static const char* const kKind[] = {"flat", "quad mesh", "triangle mesh"};
  st.SetLabel(std::string(integrator_name(integ)) + " " + kKind[kind]);
  std::vector<std::string> set = {"net.points=[71,71]", "simulation.dt_s=0.0004",
                                  std::string("simulation.integrator=") + integrator_name(integ)};
  if (kind > 0) {
    const Scene flat = load_scene(kScenes + "cloth.toml", set);
    set = {std::string("simulation.integrator=") + integrator_name(integ),
           "simulation.dt_s=0.0004",
           "net.shape=\"mesh\"",
           "net.mesh=\"" + grid_obj(71, kind == 2, flat.net.size_m.x(), 0.0, 0.0) + "\"",
           "net.mesh_translation_m=[" + std::to_string(flat.net.origin_m.x()) + "," +
               std::to_string(flat.net.origin_m.y()) + "," + std::to_string(flat.net.origin_m.z()) + "]",
           "net.pins=[\"border\"]"};
  }
  const Scene sc = load_scene(kScenes + "cloth.toml", set);
  st.counters["springs"] = static_cast<double>(sc.model.n_springs());
  run_scene(st, sc, 0.01);
}
BENCHMARK(MeshNet)
    ->ArgsProduct({{0, 1, 2},
                   {static_cast<int>(Integrator::kSymplecticEuler), static_cast<int>(Integrator::kImplicitEuler)}})
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();

// The basket with a ball (explicit Euler, its own integrator), and with
// range(0) = 1 a rippled sheet of 9,800 triangles just above the ground
// under it as a mesh obstacle. The issue-34 target: at most 10 % more a step.
void BasketOverMesh(benchmark::State& st) {
  const bool mesh = st.range(0) == 1;
  st.SetLabel(mesh ? "with a 9,800-triangle obstacle" : "without");
  std::vector<std::string> set = {"thrower.count=1"};
  if (mesh) {
    set.push_back("obstacles.0.shape=\"mesh\"");
    set.push_back("obstacles.0.mesh=\"" + grid_obj(71, true, 8.0, -0.95, 0.02) + "\"");
  }
  const Scene sc = load_scene(kScenes + "basket.toml", set);
  run_scene(st, sc, 1.0);
}
BENCHMARK(BasketOverMesh)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond)->UseRealTime();

// The peer net (scenes/peer_net.toml) at n x n knots under implicit Euler,
// CG capped at range(1) iterations: each benchmark iteration runs the whole
// drop from rest (release, impact, bouncing, settling) for range(2)
// simulated seconds. Reports the steps per second over all of it, how far
// below the net's plane the ball's bottom sits at the end ("sag_m"), the
// deepest it went ("max_sag_m"), and whether it was held (the ball's centre
// never below the net's lowest knot).
void PeerNet(benchmark::State& st) {
  const auto n = st.range(0), iterations = st.range(1);
  const double seconds = static_cast<double>(st.range(2));
  st.SetLabel("implicit_euler " + std::to_string(n) + "x" + std::to_string(n) +
              ", CG <= " + std::to_string(iterations));
  const Scene sc =
      load_scene(kScenes + "peer_net.toml", {"net.points=[" + std::to_string(n) + "," + std::to_string(n) + "]",
                                             "simulation.cg_max_iterations=" + std::to_string(iterations)});
  const double plane = sc.net.origin_m.y(), radius = sc.model.throws[0].radius_m;
  bool held = true;
  double sag = 0.0, max_sag = 0.0, cg = 0.0;
  std::int64_t steps = 0;
  for (auto _ : st) {
    State s = initial_state(sc.model);
    Simulation sim(sc.model, s);
    while (s.t_s < seconds - 0.5 * sc.model.dt_s) {
      sim.step(s);
      held = held && s.bx(1, 0) > s.x.row(1).minCoeff();
      max_sag = std::max(max_sag, plane - (s.bx(1, 0) - radius));
    }
    sag = plane - (s.bx(1, 0) - radius);
    steps += s.steps;
    cg = static_cast<double>(sim.profile().cg_iterations) / static_cast<double>(s.steps);
  }
  st.counters["steps/s"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
  st.counters["sag_m"] = sag;
  st.counters["max_sag_m"] = max_sag;
  st.counters["held"] = held ? 1.0 : 0.0;
  st.counters["cg/step"] = cg;
}
// Capped CG: 10 iterations hold the ball at 64 x 64; 128 x 128 needs more.
BENCHMARK(PeerNet)->Args({64, 10, 3})->Args({128, 20, 2})->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

// The local-global step's global solve on the peer net at n x n knots and
// dt 1/60 s, three right-hand sides: range(1) 0 is Eigen's SimplicialLDLT
// with swish's three-column solve, 1 CHOLMOD's simplicial LDL^T (the one the
// integrator uses, on range(2) threads: x and y on one, z on the other). Run
// with --benchmark_enable_random_interleaving=true to alternate them.
void GlobalSolve(benchmark::State& st) {
  const auto n = st.range(0);
  const bool cholmod = st.range(1) == 1;
  const int threads = static_cast<int>(st.range(2));
  st.SetLabel(std::string(cholmod ? "CHOLMOD " : "Eigen, three columns ") + std::to_string(n) + "x" +
              std::to_string(n) + ", " + std::to_string(threads) + (threads == 1 ? " thread" : " threads"));
  const int before = thread_count();
  set_thread_count(threads);
  const Model m =
      load_scene(kScenes + "peer_net.toml", {"net.points=[" + std::to_string(n) + "," + std::to_string(n) + "]"}).model;
  GlobalMatrix a(cholmod ? Factoriser::kCholmod : Factoriser::kEigen);
  a.prepare(m, 1.0 / 60.0, linear_terms(m));
  const Eigen::Matrix<double, Eigen::Dynamic, 3> b =
      Eigen::Matrix<double, Eigen::Dynamic, 3>::Random(static_cast<Eigen::Index>(a.knot_of().size()), 3);
  Eigen::Matrix<double, Eigen::Dynamic, 3> x = b;
  for (auto _ : st) {
    x = b;
    a.solve(x);
    benchmark::DoNotOptimize(x.data());
  }
  st.counters["nnz(L)"] = static_cast<double>(a.factor_nonzeros());
  set_thread_count(before);
}
BENCHMARK(GlobalSolve)
    ->Args({64, 0, 1})
    ->Args({128, 0, 1})
    ->ArgsProduct({{64, 128}, {1}, {1, 2}})
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();

// One hand-off to the pool and back, range(0) threads: a parallel_for over
// two chunks of nothing (range(1) 0) or a parallel_team with one barrier
// (range(1) 1). What each parallel region of a step costs before its work.
void HandOff(benchmark::State& st) {
  const int threads = static_cast<int>(st.range(0));
  const bool team = st.range(1) == 1;
  st.SetLabel(std::string(team ? "parallel_team + barrier, " : "parallel_for, ") + std::to_string(threads) +
              " threads");
  const int before = thread_count();
  set_thread_count(threads);
  std::size_t sink = 0;
  for (auto _ : st) {
    if (team)
      parallel_team(true, [&](Team& t) {
        t.barrier();
        if (t.part() == 0) ++sink;
      });
    else
      parallel_for(
          2,
          [&](std::size_t b, std::size_t) {
            if (b == 0) ++sink;
          },
          1);
    benchmark::DoNotOptimize(sink);
  }
  set_thread_count(before);
}
BENCHMARK(HandOff)->ArgsProduct({{1, 2}, {0, 1}})->Unit(benchmark::kMicrosecond)->UseRealTime();

// One force pass (accumulate_forces: gravity, springs and dampers, air drag)
// over the cloth at range(0) x range(0) knots with range(1) threads.
void ForcePass(benchmark::State& st) {
  const auto n = st.range(0);
  const int threads = static_cast<int>(st.range(1));
  st.SetLabel(std::to_string(n) + "x" + std::to_string(n) + ", " + std::to_string(threads) + " threads");
  const int before = thread_count();
  set_thread_count(threads);
  const Scene sc =
      load_scene(kScenes + "cloth.toml", {"net.points=[" + std::to_string(n) + "," + std::to_string(n) + "]"});
  const State s = initial_state(sc.model);
  ForceBuffers buf;
  Profile prof;
  for (auto _ : st) {
    accumulate_forces(sc.model, s, buf, prof);
    benchmark::DoNotOptimize(buf.f.data());
  }
  set_thread_count(before);
}
BENCHMARK(ForcePass)->ArgsProduct({{64, 128}, {1, 2}})->Unit(benchmark::kMicrosecond)->UseRealTime();

// The cloth at range(0) x range(0) knots under integrator range(1) with
// range(2) threads. Run with --benchmark_enable_random_interleaving=true and
// repetitions to alternate one and two threads in one run.
void Threads(benchmark::State& st) {
  const auto n = st.range(0);
  const auto integ = static_cast<Integrator>(st.range(1));
  const int threads = static_cast<int>(st.range(2));
  st.SetLabel(std::string(integrator_name(integ)) + " " + std::to_string(n) + "x" + std::to_string(n) + ", " +
              std::to_string(threads) + (threads == 1 ? " thread" : " threads"));
  const int before = thread_count();
  set_thread_count(threads);
  const Scene sc =
      load_scene(kScenes + "cloth.toml", {"net.points=[" + std::to_string(n) + "," + std::to_string(n) + "]",
                                          std::string("simulation.integrator=") + integrator_name(integ)});
  run_scene(st, sc, 0.01);
  set_thread_count(before);
}
BENCHMARK(Threads)
    ->ArgsProduct({{64, 128},
                   {static_cast<int>(Integrator::kSymplecticEuler), static_cast<int>(Integrator::kLocalGlobal)},
                   {1, 2}})
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();

}  // namespace
}  // namespace swish

BENCHMARK_MAIN();
