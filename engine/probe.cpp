#include "engine/probe.hpp"

#include <algorithm>

#include "engine/monitor.hpp"
#include "engine/simulation.hpp"

namespace swish {

StabilityEstimate probe_stability(const Model& model, double seconds, double every_s) {
  StabilityEstimate worst = estimate_stability(model);
  Model probe = model;
  probe.integrator = Integrator::kImplicitEuler;
  State s = initial_state(probe);
  Simulation sim(probe, s);
  const auto take = [&] {
    const StabilityEstimate e = estimate_stability(probe, s);
    if (e.omega2_max > worst.omega2_max) {
      worst.omega2_max = e.omega2_max;
      worst.gamma_max = e.gamma_max;
    }
    if (e.gamma_top > worst.gamma_top) {
      worst.gamma_top = e.gamma_top;
      worst.omega2_at_gamma_top = e.omega2_at_gamma_top;
    }
    for (int i = 0; i < kIntegratorCount; ++i) worst.max_dt_s[i] = std::min(worst.max_dt_s[i], e.max_dt_s[i]);
  };
  try {
    for (double next = every_s; s.t_s < seconds - 0.5 * probe.dt_s;) {
      sim.step(s);
      if (s.t_s >= next - 0.5 * probe.dt_s) {
        take();
        next += every_s;
      }
    }
  } catch (const InstabilityError&) {
    // The probe's own run stopped; what it saw so far stands.
  }
  return worst;
}

}  // namespace swish
