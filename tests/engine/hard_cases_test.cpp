// The stability suite: every hard case (scenes/hard/) under every integrator,
// each pair's outcome stated here beforehand. "Bounded" means the whole run
// stays finite, its energy never exceeds the start plus what the effects put
// in (thrown balls), no particle sits below the ground by more than epsilon,
// no ball passes through the net, and, where strain limiting is on, no string
// stretches past its bound. "Diagnosed" means the stability monitor stops the
// run with its message, before any non-finite state is kept. `swish check`'s
// stable-step estimate must predict the explicit integrators' outcomes.
//
// Each pair also writes its cell of the README's table to
// $SWISH_HARD_CASES_DIR/<scene>.<integrator>.cell (tools/hard_cases_table.sh
// assembles them and checks the README).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/contacts/net_passage.hpp"
#include "engine/energy.hpp"
#include "engine/integrators/integrators.hpp"
#include "engine/monitor.hpp"
#include "engine/probe.hpp"
#include "engine/simulation.hpp"
#include "engine/strain_limit.hpp"
#include "scene/scene_loader.hpp"

namespace swish {
namespace {

enum class Outcome { kBounded, kDiagnosed };
using Outcomes = std::array<Outcome, kIntegratorCount>;

// Per integrator, in Integrator order (explicit Euler, symplectic Euler,
// midpoint, RK4, implicit Euler, local-global): a new integrator fails to compile here
// until its outcome on every case is stated.
template <typename... O>
constexpr Outcomes per_integrator(O... outcome) {
  static_assert(sizeof...(O) == kIntegratorCount, "state the outcome of every integrator on this case");
  return {outcome...};
}

struct HardCase {
  const char* scene;
  Outcomes expected;
};

constexpr Outcome B = Outcome::kBounded, D = Outcome::kDiagnosed;
// check's estimate predicts an explicit pair's outcome unless it lies within
// this fraction of the scene's dt.
constexpr double kUndecided = 0.05;

// Stated beforehand; implicit Euler and local-global are bounded on every one
// (local-global also at dt 1/60 s: LocalGlobalAtLargeStep below).
const HardCase kCases[] = {
    {"stiff", per_integrator(D, D, B, B, B, B)},          // 1e5 N/m: symplectic's limit 0.90 ms < dt
    {"heavy_damping", per_integrator(D, D, D, D, B, B)},  // damper 150 N s/m: the reference's explosion
    {"large_step", per_integrator(D, D, D, D, B, B)},     // dt 1/60 s
    {"fast_ball", per_integrator(B, B, B, B, B, B)},      // 0.05 m ball at 30 m/s, knots 0.22 m apart
    {"pile", per_integrator(B, B, B, B, B, B)},           // 30 balls in the basket
    {"long_rest", per_integrator(B, B, B, B, B, B)},      // 60 s at rest
    // 20 kg on a net pinned at its corners. RK4 restated in session 5 (ball-net
    // contacts without a separating bias velocity): it holds at 1 ms, with
    // check's probe at 0.96 ms, within the band where the estimate does not decide.
    {"heavy_ball", per_integrator(D, D, D, B, B, B)},
    {"degenerate", per_integrator(B, B, B, B, B, B)},  // coincident balls, zero-length spring, knots below ground
    // The hoop's colliders at once (a mesh net, a rim, a board): its light
    // knots (1.9 g on 800 N/m) put the two first-order explicit ones past
    // their limits (0.77 and 0.80 ms) at dt 1 ms.
    {"hoop_shots", per_integrator(D, D, B, B, B, B)},
};

struct CaseRun {
  bool stopped = false;
  double stop_t_s = 0.0;
  std::string message;
  std::vector<std::string> failures;  // broken "bounded" conditions, each once
  double worst_energy_excess_j = -1e300, worst_energy_at_s = 0.0;
  double deepest_below_ground_m = 0.0;

  void fail(const std::string& what) {
    if (std::find(failures.begin(), failures.end(), what) == failures.end()) failures.push_back(what);
  }
};

CaseRun run_case(const Scene& sc) {
  const Model& m = sc.model;
  CaseRun run;
  State s = initial_state(m);
  Simulation sim(m, s);
  // Through the net: a ball's centre crossing a cell of its surface (net_passage.hpp).
  PassageWatch passage(m);
  passage.look(s);
  try {
    while (s.t_s < sc.duration_s - 0.5 * m.dt_s) {
      sim.step(s);
      if (!std::isfinite(s.x.sum() + s.v.sum() + s.bx.sum() + s.bv.sum() + s.bw.sum())) {
        run.fail("non-finite state kept");
        break;
      }
      for (Eigen::Index p = 0; p < s.x.cols(); ++p)
        if (m.inv_mass[p] != 0.0)
          run.deepest_below_ground_m = std::max(run.deepest_below_ground_m, m.ground_y_m - s.x(1, p));
      for (const Passage& p : passage.look(s)) run.fail("ball " + std::to_string(p.ball) + " passed through the net");
      if (m.has(Effect::kStrainLimit) && max_string_stretch(m, s) > (1.0 + m.max_stretch) * 1.001)
        run.fail("a string stretched past " + std::to_string(1.0 + m.max_stretch) + " times its rest length");
      if (s.steps % 10 == 0) {
        // Less rounding: a net at rest (settled before time 0) sums to its
        // start's energy within a few ulps of the budget, above or below.
        const double budget = sim.monitor().start_energy_j() + sim.monitor().injected_j();
        const double excess = energy(m, s).total() - budget - 1e-12 * std::max(1.0, std::abs(budget));
        if (excess > run.worst_energy_excess_j) run.worst_energy_at_s = s.t_s;
        run.worst_energy_excess_j = std::max(run.worst_energy_excess_j, excess);
      }
    }
  } catch (const InstabilityError& e) {
    run.stopped = true;
    run.stop_t_s = e.t_s;
    run.message = e.what();
  }
  if (!run.stopped) {
    if (run.worst_energy_excess_j > 0.0)
      run.fail("energy rose " + std::to_string(run.worst_energy_excess_j * 1e6) + " uJ above what was put in, at " +
               std::to_string(run.worst_energy_at_s) + " s");
    if (run.deepest_below_ground_m > m.epsilon_m)
      run.fail("a particle sank " + std::to_string(run.deepest_below_ground_m) + " m below the ground");
  }
  return run;
}

std::string scene_path(const std::string& name) {
  return std::string(SWISH_SOURCE_DIR) + "/scenes/hard/" + name + ".toml";
}

std::string fixed(double v, int digits) {
  std::ostringstream o;
  o.setf(std::ios::fixed);
  o.precision(digits);
  o << v;
  return o.str();
}

void write_cell(const std::string& scene, Integrator integ, const std::string& cell) {
  const char* dir = std::getenv("SWISH_HARD_CASES_DIR");
  if (dir == nullptr) return;
  std::filesystem::create_directories(dir);
  std::ofstream(std::string(dir) + "/" + scene + "." + integrator_name(integ) + ".cell") << cell << "\n";
}

struct Pair {
  HardCase c;
  Integrator integ;
};

// How GoogleTest names a pair in its output (instead of its bytes).
void PrintTo(const Pair& p, std::ostream* os) { *os << p.c.scene << " under " << integrator_name(p.integ); }

class HardCases : public ::testing::TestWithParam<Pair> {};

TEST_P(HardCases, OutcomeAsStated) {
  const auto [c, integ] = GetParam();
  const Scene sc = load_scene(scene_path(c.scene), {std::string("simulation.integrator=") + integrator_name(integ)});
  const Outcome expected = c.expected[static_cast<int>(integ)];
  const CaseRun run = run_case(sc);

  // No pair may end in non-finite values, diagnosed or not.
  for (const auto& f : run.failures) EXPECT_NE(f, "non-finite state kept");
  if (expected == Outcome::kBounded) {
    EXPECT_FALSE(run.stopped) << run.message;
    for (const auto& f : run.failures) ADD_FAILURE() << f;
  } else {
    EXPECT_TRUE(run.stopped) << "expected the monitor to stop it";
    EXPECT_NE(run.message.find("Likely cause"), std::string::npos) << run.message;
    EXPECT_NE(run.message.find("Remedy"), std::string::npos) << run.message;
  }

  // swish check's estimate predicts the explicit integrators' outcome.
  const IntegratorKind kind = integrator_info(integ).kind;
  if (kind != IntegratorKind::kImplicitEuler && kind != IntegratorKind::kLocalGlobal) {
    const StabilityEstimate est = probe_stability(sc.model, std::min(3.0, sc.duration_s));
    // A linear estimate over sampled states: within 5% of dt it does not decide.
    const double limit = est.max_dt_s[static_cast<int>(integ)], dt = sc.model.dt_s;
    if (std::abs(limit - dt) > kUndecided * dt) {
      const bool predicted_stable = limit >= dt;
      EXPECT_EQ(predicted_stable, !run.stopped) << "check estimates dt <= " << limit << " s against dt " << dt;
    }
  }

  const std::string cell = run.stopped ? "diagnosed at " + fixed(run.stop_t_s, 3) + " s"
                                       : (run.failures.empty() ? "bounded" : "FAILED: " + run.failures.front());
  write_cell(c.scene, integ, cell);
}

std::vector<Pair> all_pairs() {
  std::vector<Pair> out;
  for (const HardCase& c : kCases)
    for (int i = 0; i < kIntegratorCount; ++i) out.push_back({c, static_cast<Integrator>(i)});
  return out;
}

std::string pair_name(const ::testing::TestParamInfo<Pair>& param) {
  return std::string(param.param.c.scene) + "_" + integrator_name(param.param.integ);
}

INSTANTIATE_TEST_SUITE_P(Suite, HardCases, ::testing::ValuesIn(all_pairs()), pair_name);

// Every shipped scene (scenes/*.toml) runs its whole duration under its own
// integrator and step, bounded as a hard case is: a scene swish ships that
// the monitor stops, or that puts energy in or a ball through the net, is
// broken. (The disc trampoline blew up at 2.48 s under its own implicit
// Euler for a session before this test.) The peer net's 10 s under
// local-global, 20 s of the suite, is LocalGlobal.HoldsTheBallOnThePeerNet's.
std::vector<std::string> shipped_scenes() {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(std::string(SWISH_SOURCE_DIR) + "/scenes"))
    if (e.path().extension() == ".toml" && e.path().stem() != "peer_net") out.push_back(e.path().stem().string());
  std::sort(out.begin(), out.end());
  return out;
}

class ShippedScenes : public ::testing::TestWithParam<std::string> {};

TEST_P(ShippedScenes, RunTheirWholeDurationBounded) {
  const Scene sc = load_scene(std::string(SWISH_SOURCE_DIR) + "/scenes/" + GetParam() + ".toml");
  const CaseRun run = run_case(sc);
  EXPECT_FALSE(run.stopped) << run.message;
  for (const auto& f : run.failures) ADD_FAILURE() << f;
}

INSTANTIATE_TEST_SUITE_P(Suite, ShippedScenes, ::testing::ValuesIn(shipped_scenes()),
                         [](const ::testing::TestParamInfo<std::string>& p) { return p.param; });

// Local-global at dt 1/60 s on every hard case, at its default iterations
// (10) and at one, stated beforehand: bounded on every one. Two were open
// until session 11: the pile of 30 balls at one iteration (the holds'
// active set did not settle in 50 rounds and a ball was thrown at 243 m/s;
// projected Gauss-Seidel takes over then) and the 20 kg ball at ten (the
// strain limiter stopped at 50 sweeps; it needs up to 84).
class LocalGlobalAtLargeStep : public ::testing::TestWithParam<std::tuple<const char*, int>> {};

TEST_P(LocalGlobalAtLargeStep, OutcomeAsStated) {
  const auto [scene, iterations] = GetParam();
  const Scene sc =
      load_scene(scene_path(scene), {"simulation.integrator=local_global", "simulation.dt_s=0.016666666666666666",
                                     "simulation.iterations=" + std::to_string(iterations)});
  const CaseRun run = run_case(sc);
  for (const auto& f : run.failures) EXPECT_NE(f, "non-finite state kept");
  EXPECT_FALSE(run.stopped) << scene << " at " << iterations << " iterations: " << run.message;
  for (const auto& f : run.failures) ADD_FAILURE() << scene << " at " << iterations << " iterations: " << f;
}

INSTANTIATE_TEST_SUITE_P(Suite, LocalGlobalAtLargeStep,
                         ::testing::Combine(::testing::Values("stiff", "heavy_damping", "large_step", "fast_ball",
                                                              "pile", "long_rest", "heavy_ball", "degenerate",
                                                              "hoop_shots"),
                                            ::testing::Values(1, 10)),
                         [](const ::testing::TestParamInfo<std::tuple<const char*, int>>& p) {
                           return std::string(std::get<0>(p.param)) + "_" + std::to_string(std::get<1>(p.param)) +
                                  "_iterations";
                         });

}  // namespace
}  // namespace swish
