// Friction takes energy and never gives it, under every integrator: a
// spinning ball sliding across a net, one skidding on the ground and one
// landing off-centre on it, each contact answered with Coulomb friction that
// spins the balls (ball_spin). The scene's total energy, the balls' rotation
// included, never rises above what it held once the last ball was in.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "engine/energy.hpp"
#include "engine/model.hpp"
#include "engine/simulation.hpp"
#include "engine/stable_step.hpp"
#include "scene/scene_loader.hpp"
#include "tests/engine/test_models.hpp"

namespace swish {
namespace {

// The peer net made small and soft enough for the explicit integrators to
// run it at a tenth of their stable step, with three frictional balls.
Scene frictional_scene(Integrator integrator) {
  std::vector<std::string> sets = {
      "net.points=[14,14]", "net.structural.stiffness_n_m=800.0", "net.structural.damper_n_s_m=0.5",
      "net.shear.stiffness_n_m=200.0", "net.shear.damper_n_s_m=0.1", "net.bending.stiffness_n_m=40.0",
      "net.bending.damper_n_s_m=0.02", "effects.ball_spin=true", "effects.ball_ball=true",
      // Across the net, sliding and spinning; onto the ground beside it,
      // skidding; and onto that ball, off its centre.
      "throws=[{time_s=0.0, position_m=[-0.2,1.25,0.0], velocity_m_s=[1.2,-1.0,0.4], spin_rad_s=[0.0,25.0,-15.0]},"
      "{time_s=0.0, position_m=[0.9,0.3,0.0], velocity_m_s=[-0.5,-1.0,0.3], spin_rad_s=[20.0,0.0,10.0]},"
      "{time_s=0.0, position_m=[0.95,0.65,0.03], velocity_m_s=[-0.5,-1.0,0.3], spin_rad_s=[0.0,0.0,0.0]}]"};
  sets.push_back(std::string("simulation.integrator=\"") + integrator_name(integrator) + "\"");
  Scene sc = load_scene(std::string(SWISH_SOURCE_DIR) + "/scenes/peer_net.toml", sets);
  const double stable = estimate_stability(sc.model).max_dt_s[static_cast<std::size_t>(integrator)];
  sc.model.dt_s = std::min(1e-3, 0.1 * stable);
  return sc;
}

TEST(FrictionEnergy, NoContactOfAFrictionalBallGainsEnergyUnderAnyIntegrator) {
  for (const Integrator integrator : test::all_integrators()) {
    const Scene sc = frictional_scene(integrator);
    const Model& m = sc.model;
    ASSERT_TRUE(m.has(Effect::kBallSpin));
    State s = initial_state(m);
    Simulation sim(m, s);
    while (static_cast<std::size_t>(s.n_balls()) < m.throws.size()) sim.step(s);
    const double start = energy(m, s).total();
    double highest = start, spin_most = 0.0, closest = 1e9;
    while (s.t_s < 1.0) {
      sim.step(s);
      highest = std::max(highest, energy(m, s).total());
      for (int b = 0; b < s.n_balls(); ++b) spin_most = std::max(spin_most, s.bw.col(b).norm());
      closest = std::min(closest, (s.bx.col(1) - s.bx.col(2)).norm());
    }
    const char* name = integrator_name(integrator);
    // Explicit Euler gains energy of its own: 1/2 m h^2 g^2 a step on a ball
    // in flight, which bounds what it may gain here; the others gain none.
    const double own = integrator == Integrator::kExplicitEuler
                           ? 0.5 * static_cast<double>(s.steps * s.n_balls()) * m.throws[0].mass_kg * m.dt_s * m.dt_s *
                                 m.gravity_m_s2.squaredNorm()
                           : 0.0;
    EXPECT_LE(highest, start + own + 1e-9 * std::abs(start))
        << name << ": rose " << highest - start << " J, the method's own gain at most " << own << " J";
    // The contacts happened: the balls met, and friction spun them.
    EXPECT_LT(closest, 2.0 * m.throws[1].radius_m + m.epsilon_m) << name;
    EXPECT_GT(spin_most, 1.0) << name;
  }
}

// The implicit integrators hold a ball's contacts in their solves and answer
// friction there (held_friction.hpp): a ball thrown spinning into the peer
// net spins down (it kept its spin for 10 s under local-global when the
// holds had no friction), and the scene's energy never rises.
TEST(FrictionEnergy, ASpinningBallInTheNetSpinsDownUnderBothImplicitIntegrators) {
  // Each at its own step: local-global at a film's, implicit Euler at the
  // scene's 1 ms (at 1/60 s its linearised contact gains energy at the
  // impact with friction off too: NOTES.md).
  for (const auto& [integrator, dt] : {std::pair{Integrator::kImplicitEuler, std::string("0.001")},
                                       std::pair{Integrator::kLocalGlobal, std::string("0.016666666666666666")}}) {
    const Scene sc = load_scene(std::string(SWISH_SOURCE_DIR) + "/scenes/peer_net.toml",
                                {"net.points=[24,24]", "simulation.dt_s=" + dt,
                                 std::string("simulation.integrator=\"") + integrator_name(integrator) + "\"",
                                 "throws.0.velocity_m_s=[0.6,-1.0,0.3]", "throws.0.spin_rad_s=[0.0,30.0,20.0]"});
    const Model& m = sc.model;
    State s = initial_state(m);
    Simulation sim(m, s);
    sim.step(s);
    const double spin0 = s.bw.col(0).norm(), start = energy(m, s).total();
    double highest = start;
    while (s.t_s < 3.0) {
      sim.step(s);
      highest = std::max(highest, energy(m, s).total());
    }
    const char* name = integrator_name(integrator);
    EXPECT_LT(s.bw.col(0).norm(), 0.6 * spin0) << name;
    EXPECT_LE(highest, start + 1e-9 * std::abs(start)) << name << ": rose " << highest - start << " J";
    EXPECT_GT(s.bx(1, 0), 0.8) << name << ": held";
  }
}

}  // namespace
}  // namespace swish
