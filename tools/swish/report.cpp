#include "tools/swish/report.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "engine/integrators/local_global.hpp"

namespace swish::cli {

std::string num(double v, int digits) {
  if (std::isinf(v)) return "any";
  std::ostringstream o;
  o << std::setprecision(digits) << v;
  return o.str();
}

void print_model(std::ostream& out, const Scene& scene, const StabilityEstimate& est) {
  const Model& m = scene.model;
  auto row = [&](const std::string& k) -> std::ostream& { return out << std::left << std::setw(12) << k; };
  row("scene") << scene.path << "\n";
  const std::size_t np = m.n_particles(), pinned = m.n_pinned();
  double total_mass = 0.0;
  for (Eigen::Index p = 0; p < m.mass_kg.size(); ++p) total_mass += m.mass_kg[p];
  row("net") << (scene.net.shape == NetShape::kBox ? "box" : "flat") << ", " << m.capsules.size()
             << " frame capsules\n";
  row("particles") << np << " (" << pinned << " pinned, " << np - pinned << " free), " << num(total_mass)
                   << " kg in all, lightest " << num(m.mass_kg.size() ? m.mass_kg.minCoeff() : 0.0) << " kg\n";
  row("springs") << m.n_springs() << " in all\n";
  for (int k = 0; k < kSpringKinds; ++k) {
    const SpringSet& s = m.springs[k];
    row("") << "  " << std::setw(11) << spring_kind_name(static_cast<SpringKind>(k)) << std::right << std::setw(6)
            << s.size() << std::left;
    if (s.size())
      out << "  ks " << num(s.stiffness_n_m) << " N/m, kd " << num(s.damper_n_s_m) << " N s/m";
    else
      out << "  (none)";
    out << "\n";
  }
  row("balls") << m.throws.size() << " thrown";
  for (std::size_t b = 0; b < m.throws.size() && b < 6; ++b)
    out << (b ? ", " : ": ") << "t " << num(m.throws[b].time_s) << " s";
  if (m.throws.size() > 6) out << ", ...";
  out << "\n";
  row("colliders") << "ground plane y = " << num(m.ground_y_m) << " m";
  if (!m.capsules.empty())
    out << "; frame of " << m.capsules.size() << " capsules, radius " << num(m.capsules[0].radius_m) << " m";
  out << "\n";
  std::string on, off;
  for (int e = 0; e < kEffectCount; ++e) {
    std::string& list = m.on[e] ? on : off;
    list += (list.empty() ? "" : " ") + std::string(effect_name(static_cast<Effect>(e)));
  }
  row("effects on") << (on.empty() ? "(none)" : on) << "\n";
  row("effects off") << (off.empty() ? "(none)" : off) << "\n";
  row("integrator") << integrator_name(m.integrator) << ", dt " << num(m.dt_s) << " s, " << num(scene.duration_s)
                    << " s by default\n";
  row("stable dt") << "from the stiffest mode (at rest, and over the probe run unless --probe 0): omega "
                   << num(std::sqrt(est.omega2_max)) << " rad/s, damping " << num(est.gamma_max) << " 1/s (ks "
                   << num(est.max_stiffness_n_m) << " N/m, kd " << num(est.max_damper_n_s_m)
                   << " N s/m, lightest particle " << num(est.min_mass_kg) << " kg)"
                   << (est.gamma_top > 0.0 ? "; the dampers' fastest mode " + num(est.gamma_top) + " 1/s at omega " +
                                                 num(std::sqrt(std::max(0.0, est.omega2_at_gamma_top))) + " rad/s"
                                           : std::string())
                   << "\n";
  for (int i = 0; i < kIntegratorCount; ++i) {
    const double d = est.max_dt_s[i];
    row("") << "  " << std::setw(18) << integrator_name(static_cast<Integrator>(i))
            << (d == 0.0 ? std::string("unstable at any dt") : (std::isinf(d) ? "any dt" : "dt <= " + num(d, 3) + " s"))
            << (static_cast<Integrator>(i) == m.integrator ? "   <- this scene" : "") << "\n";
  }
}

LocalGlobalReport local_global_report(const Model& m) {
  LocalGlobalReport r;
  if (m.integrator != Integrator::kLocalGlobal) return r;
  r.applies = true;
  r.rho = local_global_rate(m, m.dt_s);
  r.left = std::pow(r.rho, m.lg_iterations);
  r.needed = iterations_to_converge(r.rho);
  return r;
}

void print_local_global(std::ostream& out, const Model& m, const LocalGlobalReport& r) {
  if (!r.applies) return;
  out << std::left << std::setw(12) << "iterations" << m.lg_iterations << " a step"
      << (m.lg_chebyshev ? " (Chebyshev in steps without a ball on the net)" : "")
      << "; each plain one shrinks a step's error by " << num(r.rho, 4) << " here (measured at rest, dt " << num(m.dt_s)
      << " s): " << m.lg_iterations << " leave " << num(100.0 * r.left, 3) << "% of it, " << r.needed
      << " would leave 10%\n";
}

std::string local_global_warning(const Model& m, const LocalGlobalReport& r) {
  if (!r.applies || r.left <= 0.1) return "";
  std::ostringstream o;
  o << "warning: local_global's " << m.lg_iterations << " iterations leave about " << num(100.0 * r.left, 3)
    << "% of each step's solve error at dt " << num(m.dt_s)
    << " s (too few to converge): the net moves as if stiffer across its strings and softer along them, and a ball "
       "sags less; set simulation.iterations towards "
    << r.needed << " or lower simulation.dt_s (swish accuracy measures what the iterations cost and buy)";
  return o.str();
}

std::string stability_warning(const Model& m, const StabilityEstimate& est) {
  const double limit = est.max_dt_s[static_cast<int>(m.integrator)];
  if (limit >= m.dt_s) return "";
  std::ostringstream o;
  o << "warning: dt " << num(m.dt_s) << " s exceeds " << integrator_name(m.integrator) << "'s estimated stable step ";
  if (limit == 0.0)
    o << "(it is unstable at any dt here: nothing damps its growth)";
  else
    o << num(limit, 3) << " s";
  o << "; expect the stability monitor to stop the run";
  return o.str();
}

}  // namespace swish::cli
