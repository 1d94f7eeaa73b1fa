#include "tests/engine/test_models.hpp"

#include "engine/simulation.hpp"

namespace swish::test {

std::uint64_t hash_after(const Model& m, double seconds) {
  State s = initial_state(m);
  Simulation sim(m, s);
  sim.run_until(s, seconds);
  return state_hash(s);
}

Model particles(const Eigen::Matrix3Xd& x, double mass_kg, const std::vector<Effect>& effects) {
  Model m;
  m.rest_position_m = x;
  m.mass_kg = Eigen::VectorXd::Constant(x.cols(), mass_kg);
  m.pinned.assign(static_cast<std::size_t>(x.cols()), 0);
  m.finalize();
  m.set_effects(effects);
  return m;
}

Model one_spring(double mass_kg, double k, double c, double rest_m, double x0_m) {
  Eigen::Matrix3Xd x(3, 2);
  x.col(0).setZero();
  x.col(1) = Eigen::Vector3d(rest_m + x0_m, 0.0, 0.0);
  std::vector<Effect> fx{Effect::kSprings};
  if (c > 0.0) fx.push_back(Effect::kDampers);
  Model m = particles(x, mass_kg, fx);
  m.pinned[0] = 1;
  SpringSet& s = m.springs[0];
  s.i = {0};
  s.j = {1};
  s.rest_m = {rest_m};
  s.stiffness_n_m = k;
  s.damper_n_s_m = c;
  m.finalize();
  return m;
}

Model balls_only(const std::vector<Throw>& throws, const std::vector<Effect>& effects) {
  Model m = particles(Eigen::Matrix3Xd(3, 0), 1.0, effects);
  m.throws = throws;
  return m;
}

std::vector<Integrator> all_integrators() {
  std::vector<Integrator> out;
  for (int i = 0; i < kIntegratorCount; ++i) out.push_back(static_cast<Integrator>(i));
  return out;
}

}  // namespace swish::test
