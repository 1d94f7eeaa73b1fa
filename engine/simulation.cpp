#include "engine/simulation.hpp"

#include "engine/energy.hpp"
#include "engine/limits.hpp"
#include "engine/strain_limit.hpp"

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
  // Ctrl-C or SIGTERM: stop between steps, with s whole.
  honour_stop_request();
  throw_due_balls(s);
  collide_.remember(model_, s);
  const bool powered = has_power_in(model_);
  const double power_before_w = powered ? power_in(model_, s) : 0.0;
  integrate(model_.integrator, model_, s, model_.dt_s, integ_, profile_);
  const double projected = profile_.projected_j;
  if (model_.has(Effect::kStrainLimit)) limit_strain(model_, s, profile_);
  respond_to_collisions(model_, s, collide_, profile_);
  if (profile_.projected_j != projected) monitor_.inject(profile_.projected_j - projected);
  // The work of the effects that push from outside (the wind) over the step, by the trapezoid rule.
  if (powered) monitor_.inject(0.5 * model_.dt_s * (power_before_w + power_in(model_, s)));
  ++s.steps;
  s.t_s = static_cast<double>(s.steps) * model_.dt_s;
  monitor_.check(model_, s);
}

void Simulation::run_until(State& s, double t_end_s) {
  while (s.t_s < t_end_s - 0.5 * model_.dt_s) step(s);
}

}  // namespace swish
