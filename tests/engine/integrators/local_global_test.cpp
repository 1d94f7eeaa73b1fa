// The local-global step (engine/integrators/local_global.cpp) against closed
// forms: on a spring that stays on one line the local step is exact, so one
// iteration is the backward Euler step; on a swinging chain, where it is not,
// the iterations converge to the backward Euler step (its residual goes to
// zero), Chebyshev gets there in fewer; the global matrix is factored once per
// step length; and on the peer net the ball is held at large steps and at any
// iteration count, as stated beforehand.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "engine/contacts/net_passage.hpp"
#include "engine/derivative.hpp"
#include "engine/energy.hpp"
#include "engine/integrators/integrators.hpp"
#include "engine/parallel.hpp"
#include "engine/simulation.hpp"
#include "scene/scene_loader.hpp"
#include "tests/engine/test_models.hpp"

namespace swish {
namespace {

// A knot on a damped spring, moving along it: the spring's direction never
// changes, so the local step is exact and one iteration solves the backward
// Euler step, v' = (v - h k/m x) / (1 + h c/m + h^2 k/m), x' = x + h v'.
TEST(LocalGlobal, OneIterationIsBackwardEulerOnALine) {
  const double mass = 0.5, k = 400.0, c = 2.0, rest = 1.0, x0 = 0.05, h = 0.01;
  Model m = test::one_spring(mass, k, c, rest, x0);
  m.integrator = Integrator::kLocalGlobal;
  m.lg_iterations = 1;
  m.dt_s = h;
  m.monitor.enabled = false;
  State s = initial_state(m);
  Simulation sim(m, s);
  double x = x0, v = 0.0, worst = 0.0;
  for (int n = 0; n < 100; ++n) {
    sim.step(s);
    v = (v - h * k / mass * x) / (1.0 + h * c / mass + h * h * k / mass);
    x += h * v;
    worst = std::max(worst, std::abs(s.x(0, 1) - rest - x));
    ASSERT_EQ(s.x(1, 1), 0.0);
  }
  EXPECT_LT(worst, 1e-13);
  EXPECT_GT(std::abs(x) + std::abs(v), 1e-3 * x0);  // still moving: the comparison means something
}

// A chain of knots hanging from a pinned end, let go horizontally: its
// springs turn and stretch, so the local step is not exact.
Model swinging_chain(int knots, double damper) {
  Eigen::Matrix3Xd x(3, knots);
  for (int i = 0; i < knots; ++i) x.col(i) = Eigen::Vector3d(0.1 * i, 1.0, 0.02 * i * i);
  std::vector<Effect> fx{Effect::kGravity, Effect::kSprings};
  if (damper > 0.0) fx.push_back(Effect::kDampers);
  Model m = test::particles(x, 0.05, fx);
  m.pinned[0] = 1;
  SpringSet& s = m.springs[0];
  for (int i = 0; i + 1 < knots; ++i) {
    s.i.push_back(i);
    s.j.push_back(i + 1);
    s.rest_m.push_back(0.09);
  }
  s.stiffness_n_m = 2000.0;
  s.damper_n_s_m = damper;
  // Bending springs too, so that a knot has springs of two kinds.
  SpringSet& b = m.springs[2];
  for (int i = 0; i + 2 < knots; ++i) {
    b.i.push_back(i);
    b.j.push_back(i + 2);
    b.rest_m.push_back(0.2);
  }
  b.stiffness_n_m = 300.0;
  m.finalize();
  m.integrator = Integrator::kLocalGlobal;
  m.monitor.enabled = false;
  return m;
}

// The backward Euler equations' residual after a step from s0 to s1,
// |M (v1 - v0) - h f(x1, v1)| over the free knots, relative to |h f(x1, v1)|.
double backward_euler_residual(const Model& m, const State& s0, const State& s1, double h) {
  ForceBuffers f;
  Profile prof;
  accumulate_forces(m, s1, f, prof);
  double r2 = 0.0, f2 = 0.0;
  for (Eigen::Index p = 0; p < s1.x.cols(); ++p) {
    if (m.pinned[static_cast<std::size_t>(p)]) continue;
    r2 += (m.mass_kg[p] * (s1.v.col(p) - s0.v.col(p)) - h * f.f.col(p)).squaredNorm();
    f2 += (h * f.f.col(p)).squaredNorm();
  }
  return std::sqrt(r2 / f2);
}

State one_step(Model m, int iterations, bool chebyshev, const State& from, double h) {
  m.lg_iterations = iterations;
  m.lg_chebyshev = chebyshev;
  State s = from;
  IntegratorBuffers buf;
  Profile prof;
  integrate(Integrator::kLocalGlobal, m, s, h, buf, prof);
  return s;
}

TEST(LocalGlobal, IterationsConvergeToTheBackwardEulerStep) {
  for (double damper : {0.0, 5.0}) {
    const Model m = swinging_chain(8, damper);
    const double h = 0.01;
    // From a moving state: a few steps in.
    State s = initial_state(m);
    for (int n = 0; n < 5; ++n) s = one_step(m, 50, false, s, h);
    double last = 1e300;
    for (int iterations : {1, 4, 16, 64, 256}) {
      const double r = backward_euler_residual(m, s, one_step(m, iterations, false, s, h), h);
      EXPECT_LT(r, last) << iterations << " iterations, damper " << damper;
      last = r;
    }
    EXPECT_LT(last, 1e-9) << "damper " << damper;
  }
}

TEST(LocalGlobal, ChebyshevConvergesInFewerIterations) {
  const Model m = swinging_chain(16, 2.0);
  const double h = 1.0 / 60.0;
  State s = initial_state(m);
  for (int n = 0; n < 5; ++n) s = one_step(m, 200, false, s, h);
  const State converged = one_step(m, 2000, false, s, h);
  for (int iterations : {10, 20, 40, 80}) {
    const double plain = (one_step(m, iterations, false, s, h).x - converged.x).norm();
    const double fast = (one_step(m, iterations, true, s, h).x - converged.x).norm();
    EXPECT_LT(fast, (iterations > 10 ? 0.8 : 1.0) * plain)
        << iterations << " iterations: plain " << plain << " m, Chebyshev " << fast << " m";
  }
}

// At small steps the plain iteration converges to rounding within the rate
// probe's 40 iterations; the ratios measured there are rounding's (near 1),
// and a rate of 0.9999 made Chebyshev over-relax a fast iteration: the basket
// gained 1 J in 0.2 s of flight at dt 3.2e-4 s (10 iterations). So: the rate
// grows with the step (a stiffer coupling converges slower), and at every
// step Chebyshev's 10 iterations land at least as close as plain ones.
TEST(LocalGlobal, RateGrowsWithTheStepDownToRounding) {
  const Model m = load_scene(std::string(SWISH_SOURCE_DIR) + "/scenes/basket.toml").model;
  double last = -1.0;
  for (double h : {3e-5, 1e-4, 3.1645569620253164e-4, 1e-3, 3e-3, 1e-2, 1.0 / 60.0}) {
    const double rho = local_global_rate(m, h);
    EXPECT_GE(rho, last) << "dt " << h;
    EXPECT_LT(rho, 0.99) << "dt " << h;
    last = rho;
  }
  EXPECT_LT(local_global_rate(m, 1e-4), 0.2);
}

TEST(LocalGlobal, ChebyshevIsNoWorseThanPlainAtAnyStep) {
  const Model m = swinging_chain(16, 2.0);
  for (double h : {1e-4, 3e-4, 1e-3, 1e-2, 1.0 / 30.0}) {
    State s = initial_state(m);
    for (int n = 0; n < 5; ++n) s = one_step(m, 200, false, s, h);
    const State converged = one_step(m, 2000, false, s, h);
    const double plain = (one_step(m, 10, false, s, h).x - converged.x).norm();
    const double fast = (one_step(m, 10, true, s, h).x - converged.x).norm();
    // Both at rounding's level count as equal: a billionth of the step's motion.
    const double motion = (converged.x - s.x).norm();
    EXPECT_LE(fast, plain + 1e-9 * motion)
        << "dt " << h << ": plain " << plain << " m, Chebyshev " << fast << " m, of the step's " << motion << " m";
  }
}

// One step with Anderson acceleration (window 5) and a tolerance.
State anderson_step(Model m, int most, double tolerance_m, const State& from, double h, Profile& prof) {
  m.lg_iterations = most;
  m.lg_anderson = 5;
  m.lg_tolerance_m = tolerance_m;
  State s = from;
  IntegratorBuffers buf;
  integrate(Integrator::kLocalGlobal, m, s, h, buf, prof);
  return s;
}

// A stiff chain at a film's step converges slowly (each plain iteration
// leaves most of the error); Anderson reaches the same step, the plain
// iterations' fixed point, in a small fraction of their iterations.
TEST(LocalGlobalAnderson, ReachesThePlainFixedPointInFewIterations) {
  for (double damper : {0.0, 5.0}) {
    Model m = swinging_chain(24, damper);
    // Stiff: each plain iteration leaves most of a step's error.
    m.springs[0].stiffness_n_m = 2e5;
    m.set_effects(damper > 0.0 ? std::vector<Effect>{Effect::kGravity, Effect::kSprings, Effect::kDampers}
                               : std::vector<Effect>{Effect::kGravity, Effect::kSprings});
    const double h = 1.0 / 30.0;
    State s = initial_state(m);
    for (int n = 0; n < 5; ++n) s = one_step(m, 400, false, s, h);
    const State converged = one_step(m, 400000, false, s, h);
    ASSERT_LT(backward_euler_residual(m, s, converged, h), 1e-8) << "the reference is converged";
    Profile prof;
    const State fast = anderson_step(m, 20000, 1e-10, s, h, prof);
    const double off = (fast.x - converged.x).cwiseAbs().maxCoeff();
    EXPECT_LT(off, 1e-7) << "damper " << damper;
    EXPECT_LT(prof.solver_iterations, 4000) << "damper " << damper << ": against the plain iterations' 400,000";
    // The plain iterations at Anderson's count are far off.
    const double plain =
        (one_step(m, static_cast<int>(prof.solver_iterations), false, s, h).x - converged.x).cwiseAbs().maxCoeff();
    EXPECT_GT(plain, 100.0 * off) << "damper " << damper << ", " << prof.solver_iterations << " iterations";
  }
}

// The tolerance estimates each knot's distance from the step's solution (the
// update over one minus the measured rate) and stops the iterations there:
// a tolerance ten times tighter lands at least three times closer, within
// a few times the tolerance (the probe's rate is an estimate), and takes no
// fewer iterations.
TEST(LocalGlobalAnderson, TheToleranceSetsTheDistanceFromTheSolution) {
  for (bool anderson : {false, true}) {
    const Model m = swinging_chain(16, 2.0);
    const double h = 1.0 / 60.0;
    State s = initial_state(m);
    for (int n = 0; n < 5; ++n) s = one_step(m, 400, false, s, h);
    const State converged = one_step(m, 20000, false, s, h);
    std::int64_t last = 0;
    double last_off = 1e300;
    for (double tol : {1e-2, 1e-3, 1e-4, 1e-5, 1e-6}) {
      Model mt = m;
      mt.lg_iterations = 20000;
      mt.lg_chebyshev = false;
      mt.lg_anderson = anderson ? 5 : 0;
      mt.lg_tolerance_m = tol;
      State t = s;
      IntegratorBuffers buf;
      Profile prof;
      integrate(Integrator::kLocalGlobal, mt, t, h, buf, prof);
      const double off = (t.x - converged.x).colwise().norm().maxCoeff();
      EXPECT_LT(off, 10.0 * tol) << (anderson ? "Anderson" : "plain") << ", tolerance " << tol << " m";
      EXPECT_LT(off, last_off / 3.0) << (anderson ? "Anderson" : "plain") << ", tolerance " << tol << " m";
      last_off = off;
      EXPECT_LT(prof.solver_iterations, 20000) << "the tolerance stopped it";
      EXPECT_GE(prof.solver_iterations, last) << "a tighter tolerance takes no fewer";
      last = prof.solver_iterations;
    }
  }
}

// The safeguard: a ball dropped onto the peer net at 1/60 s under Anderson
// and a tolerance is held, and the scene's energy (kinetic, gravity,
// springs) never rises above what it started with.
TEST(LocalGlobalAnderson, HoldsTheBallAndGainsNoEnergy) {
  for (const char* tol : {"0.001", "0.01"}) {
    const Scene sc = load_scene(
        std::string(SWISH_SOURCE_DIR) + "/scenes/peer_net.toml",
        {"net.points=[24,24]", "simulation.integrator=local_global", "simulation.dt_s=0.016666666666666666",
         "simulation.iterations=500", "simulation.anderson=5", std::string("simulation.tolerance_m=") + tol});
    const Model& m = sc.model;
    State s = initial_state(m);
    Simulation sim(m, s);
    PassageWatch passage(m);
    passage.look(s);
    while (s.n_balls() == 0) sim.step(s);  // the ball is thrown at the first step
    const double start = energy(m, s).total();
    double highest = start, lowest_margin = 1e300;
    while (s.t_s < 2.0) {
      sim.step(s);
      EXPECT_TRUE(passage.look(s).empty()) << "tolerance " << tol << ", t " << s.t_s;
      highest = std::max(highest, energy(m, s).total());
      lowest_margin = std::min(lowest_margin, s.bx(1, 0) - s.x.row(1).minCoeff());
    }
    EXPECT_LE(highest, start + 1e-9 * std::abs(start)) << "tolerance " << tol << ": the energy rose (J)";
    EXPECT_GT(lowest_margin, 0.0) << "tolerance " << tol;
    EXPECT_LT(s.bv.col(0).norm(), 0.1) << "tolerance " << tol << ": settled";
  }
}

// The step's objective is summed per knot in a fixed order, so the result
// does not depend on the thread count.
TEST(LocalGlobalAnderson, TheThreadCountChangesNoBit) {
  const Scene sc = load_scene(std::string(SWISH_SOURCE_DIR) + "/scenes/peer_net.toml",
                              {"simulation.integrator=local_global", "simulation.dt_s=0.016666666666666666",
                               "simulation.iterations=200", "simulation.anderson=5", "simulation.tolerance_m=0.001"});
  std::vector<State> ends;
  const int before = thread_count();
  for (int threads : {1, 2}) {
    set_thread_count(threads);
    State s = initial_state(sc.model);
    Simulation sim(sc.model, s);
    while (s.t_s < 0.6) sim.step(s);
    ends.push_back(s);
  }
  set_thread_count(before);
  EXPECT_EQ(state_hash(ends[0]), state_hash(ends[1]));
}

TEST(LocalGlobal, FactorsOncePerStepLength) {
  Model m = swinging_chain(8, 1.0);
  State s = initial_state(m);
  IntegratorBuffers buf;
  Profile prof;
  for (int n = 0; n < 20; ++n) integrate(Integrator::kLocalGlobal, m, s, 0.01, buf, prof);
  EXPECT_EQ(buf.local_global.matrix.factorisations(), 1);
  integrate(Integrator::kLocalGlobal, m, s, 0.005, buf, prof);
  EXPECT_EQ(buf.local_global.matrix.factorisations(), 2);
  m.springs[0].stiffness_n_m *= 2.0;
  m.set_effects({Effect::kGravity, Effect::kSprings, Effect::kDampers});
  integrate(Integrator::kLocalGlobal, m, s, 0.005, buf, prof);
  EXPECT_EQ(buf.local_global.matrix.factorisations(), 3);
  EXPECT_EQ(prof.solver_iterations, 22 * m.lg_iterations);
}

// Stated beforehand: on the peer net (64 x 64, border pinned, 1 kg ball from
// 0.5 m) at dt 1/60 s and 1/30 s, with 1, 3 and 10 iterations, the ball never
// passes the net, its centre never goes below the net's lowest knot, and
// after 3 s its bottom rests less than 0.1 m below the net's plane.
TEST(LocalGlobal, HoldsTheBallOnThePeerNet) {
  for (const char* dt : {"0.016666666666666666", "0.03333333333333333"})
    for (int iterations : {1, 3, 10}) {
      const Scene sc = load_scene(std::string(SWISH_SOURCE_DIR) + "/scenes/peer_net.toml",
                                  {"simulation.integrator=local_global", std::string("simulation.dt_s=") + dt,
                                   "simulation.iterations=" + std::to_string(iterations)});
      const Model& m = sc.model;
      State s = initial_state(m);
      Simulation sim(m, s);
      PassageWatch passage(m);
      passage.look(s);
      double lowest_margin = 1e300;
      while (s.t_s < sc.duration_s - 0.5 * m.dt_s) {
        sim.step(s);
        EXPECT_TRUE(passage.look(s).empty()) << "dt " << dt << ", " << iterations << " iterations, t " << s.t_s;
        if (s.n_balls() > 0) lowest_margin = std::min(lowest_margin, s.bx(1, 0) - s.x.row(1).minCoeff());
      }
      const double bottom = s.bx(1, 0) - m.throws[0].radius_m;
      EXPECT_GT(lowest_margin, 0.0) << "dt " << dt << ", " << iterations << " iterations";
      EXPECT_GT(bottom, 1.0 - 0.1) << "dt " << dt << ", " << iterations << " iterations";
      EXPECT_LT(bottom, 1.0) << "the ball rests in the net, not on air";
      EXPECT_LT(s.bv.col(0).norm(), 0.1) << "settled";
    }
}

// A ball resting on a fine net (128 x 128 knots, 8 mm apart) at 1/30 s:
// 657 knots, strings and cells within reach, past the 512 the step holds.
// Once it has settled, the ball is never kicked: the energy never rises and
// the ball never rises. (When the cap kept the first found, one side's cells
// went unheld and the ball was thrown up at 0.57 m/s at 3 iterations, 0.93
// at 5.) Not in the ASan stage's LocalGlobal.* (10 s here).
TEST(LocalGlobalRest, AFineNetNeverKicksTheRestingBall) {
  for (int iterations : {3, 5}) {
    const Scene sc =
        load_scene(std::string(SWISH_SOURCE_DIR) + "/scenes/peer_net.toml",
                   {"net.points=[128,128]", "simulation.integrator=local_global", "simulation.dt_s=0.0333333333333333",
                    "simulation.iterations=" + std::to_string(iterations)});
    const Model& m = sc.model;
    State s = initial_state(m);
    Simulation sim(m, s);
    double last = 0.0, worst_rise = 0.0, fastest_up = 0.0;
    while (s.t_s < 2.5) {
      sim.step(s);
      const double e = energy(m, s).total();
      if (s.t_s > 0.6) {
        worst_rise = std::max(worst_rise, e - last);
        fastest_up = std::max(fastest_up, s.bv(1, 0));
      }
      last = e;
    }
    EXPECT_LT(worst_rise, 1e-3) << iterations << " iterations: energy rose (J)";
    EXPECT_LT(fastest_up, 0.02) << iterations << " iterations: the resting ball rose (m/s)";
  }
}

}  // namespace
}  // namespace swish
