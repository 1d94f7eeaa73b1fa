#include "simulation.hpp"

#include "energy.hpp"
#include "limits.hpp"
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
  // Ctrl-C or SIGTERM: stop between steps, with s whole.
  honour_stop_request();
  throw_due_balls(s);
  collide_.remember(model_, s);
  const bool wind = model_.has(Effect::kWind);
  const double wind_before_w = wind ? wind_power(model_, s) : 0.0;
  integrate(model_.integrator, model_, s, model_.dt_s, integ_, profile_);
  const double projected = profile_.projected_j;
  if (model_.has(Effect::kStrainLimit)) limit_strain(model_, s, profile_);
  respond_to_collisions(model_, s, collide_, profile_);
  if (profile_.projected_j != projected) monitor_.inject(profile_.projected_j - projected);
  // The wind's work over the step, by the trapezoid rule.
  if (wind) monitor_.inject(0.5 * model_.dt_s * (wind_before_w + wind_power(model_, s)));
  ++s.steps;
  s.t_s = static_cast<double>(s.steps) * model_.dt_s;
  monitor_.check(model_, s);
}

void Simulation::run_until(State& s, double t_end_s) {
  while (s.t_s < t_end_s - 0.5 * model_.dt_s) step(s);
}

}  // namespace swish
