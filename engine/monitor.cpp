#include "engine/monitor.hpp"

#include <cmath>
#include <sstream>

#include "engine/energy.hpp"
#include "engine/stable_step.hpp"

namespace swish {

namespace {

std::string fmt(double v) {
  std::ostringstream o;
  o.precision(3);
  o << v;
  return o.str();
}

}  // namespace

InstabilityError::InstabilityError(double t, std::string s, std::string c, std::string r)
    : std::runtime_error("unstable at t = " + fmt(t) + " s: " + s + ". Likely cause: " + c + ". Remedy: " + r + "."),
      t_s(t),
      symptom(std::move(s)),
      cause(std::move(c)),
      remedy(std::move(r)) {}

StabilityMonitor::StabilityMonitor(const Model& m, const State& s) : start_j_(energy(m, s).total()) {}

void StabilityMonitor::check(const Model& m, const State& s) {
  if (!m.monitor.enabled) return;
  const double limit2 = m.monitor.max_speed_m_s * m.monitor.max_speed_m_s;
  // Positions: one sum, which is NaN or infinite if any entry is.
  if (!std::isfinite(s.x.sum() + s.bx.sum() + s.bq.sum() + s.bw.sum())) fail(m, s, "non-finite positions");
  for (Eigen::Index p = 0; p < s.v.cols(); ++p) {
    const double v2 = s.v.col(p).squaredNorm();
    if (!(v2 <= limit2))
      fail(m, s,
           "particle " + std::to_string(p) + " moves at " + fmt(std::sqrt(v2)) + " m/s (bound " +
               fmt(m.monitor.max_speed_m_s) + " m/s)");
  }
  for (Eigen::Index b = 0; b < s.bv.cols(); ++b) {
    const double v2 = s.bv.col(b).squaredNorm();
    if (!(v2 <= limit2))
      fail(m, s,
           "ball " + std::to_string(b) + " moves at " + fmt(std::sqrt(v2)) + " m/s (bound " +
               fmt(m.monitor.max_speed_m_s) + " m/s)");
  }
  if (++since_energy_ < m.monitor.energy_every_steps) return;
  since_energy_ = 0;
  const double budget = start_j_ + injected_j_;
  const double allowed =
      budget + m.monitor.energy_growth_j + m.monitor.energy_growth_fraction * (std::abs(start_j_) + injected_j_);
  const double now = energy(m, s).total();
  if (!(now <= allowed)) fail(m, s, "energy grew to " + fmt(now) + " J from " + fmt(budget) + " J put in");
}

void StabilityMonitor::fail(const Model& m, const State& s, const std::string& symptom) const {
  const StabilityEstimate e = estimate_stability(m);
  const double dt = m.dt_s, limit = e.max_dt_s[static_cast<int>(m.integrator)];
  const std::string name = integrator_name(m.integrator);
  std::string cause, remedy;
  if (limit < dt) {
    std::ostringstream c;
    c << name << " with stiffness " << fmt(e.max_stiffness_n_m) << " N/m and damper " << fmt(e.max_damper_n_s_m)
      << " N s/m on particles of " << fmt(e.min_mass_kg) << " kg ";
    if (limit == 0.0)
      c << "is unstable at any step (nothing damps its growth)";
    else
      c << "exceeds its stable step (dt " << fmt(dt) << " s > " << fmt(limit) << " s)";
    cause = c.str();
    remedy = limit > 0.0 ? "set simulation.dt_s below " + fmt(0.8 * limit) + ", or " : "";
    // Suggest the cheapest explicit integrator that holds at this dt, else implicit.
    std::string holds = "implicit_euler";
    for (Integrator i : {Integrator::kSymplecticEuler, Integrator::kRK4})
      if (e.max_dt_s[static_cast<int>(i)] >= 1.25 * dt) {
        holds = integrator_name(i);
        break;
      }
    remedy += "set simulation.integrator = \"" + holds + "\", which holds at dt " + fmt(dt) + " s";
  } else if (m.integrator == Integrator::kImplicitEuler) {
    // Backward Euler is linearised once per step: stable for any step on the
    // springs as they are, but not energy-safe when a step stretches the net
    // far from where it was linearised (a heavy ball dragging it metres down).
    cause =
        "implicit_euler is stable at any dt, but it linearises the springs once per step (halving a step that "
        "moves them too far, up to 8 times), and at dt " +
        fmt(dt) +
        " s the net moved too far in a step for that (a heavy or fast ball dragging it), or an extreme input (a "
        "spring of zero length) is likely";
    remedy = "lower simulation.dt_s (a step should move the net less than its mesh spacing), or lighten the throws";
  } else if (m.integrator == Integrator::kLocalGlobal) {
    // Each iteration lowers the step's energy, so the springs cannot blow it
    // up; what is left explicit (the dampers' cross terms, the ground, the
    // balls' contacts) can.
    cause = "local_global is stable at any dt on the springs, so at dt " + fmt(dt) +
            " s a part it takes from the step's start (a ball's contact with the net, the ground, the wind) or an "
            "extreme input (a spring of zero length, a ball too fast) is likely";
    remedy = "lower simulation.dt_s, or raise simulation.iterations (now " + std::to_string(m.lg_iterations) + ")";
  } else {
    if (std::isinf(limit)) {
      cause = "dt " + fmt(dt) + " s is within " + name +
              "'s estimated stable step (any), so a collision response or an extreme input (a ball too fast, a "
              "spring of zero length) is likely";
      remedy = "check the throws and the net for extreme values, or lower simulation.dt_s";
    } else {
      // The estimate is the net's at rest; a net stretched or folded under
      // a ball resists across its strings too, so its stable step shrinks.
      cause = "dt " + fmt(dt) + " s is within " + name + "'s stable step for the net at rest (" + fmt(limit) +
              " s), but a net stretched under a ball is stiffer than at rest (its strings resist across them as well "
              "as along), or a collision response or an extreme input (a ball too fast, a spring of zero length) is "
              "likely";
      remedy =
          "run swish check --probe SECONDS on the scene (the stable step over the run) and set simulation.dt_s "
          "below what it reports, or set simulation.integrator = \"implicit_euler\"";
    }
  }
  throw InstabilityError(s.t_s, symptom, cause, remedy);
}

}  // namespace swish
