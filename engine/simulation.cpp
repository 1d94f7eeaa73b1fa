#include "simulation.hpp"

#include "energy.hpp"
#include "strain_limit.hpp"

namespace swish {

Simulation::Simulation(const Model& model, const State& s) : model_(model), monitor_(model, s) {}

void Simulation::throw_due_balls(State& s) {
  while (static_cast<std::size_t>(s.n_balls()) < model_.throws.size() &&
         model_.throws[static_cast<std::size_t>(s.n_balls())].time_s <= s.t_s + 0.5 * model_.dt_s) {
    spawn_ball(model_, s);
    monitor_.inject(ball_energy(model_, s, s.n_balls() - 1));
  }
}

void Simulation::step(State& s) {
  throw_due_balls(s);
  collide_.remember(model_, s);
  integrate(model_.integrator, model_, s, model_.dt_s, integ_, profile_);
  const double projected = profile_.projected_j;
  if (model_.has(Effect::kStrainLimit)) limit_strain(model_, s, profile_);
  respond_to_collisions(model_, s, collide_, profile_);
  if (profile_.projected_j != projected) monitor_.inject(profile_.projected_j - projected);
  ++s.steps;
  s.t_s = static_cast<double>(s.steps) * model_.dt_s;
  monitor_.check(model_, s);
}

void Simulation::run_until(State& s, double t_end_s) {
  while (s.t_s < t_end_s - 0.5 * model_.dt_s) step(s);
}

}  // namespace swish
