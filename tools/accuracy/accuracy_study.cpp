#include "tools/accuracy/accuracy_study.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "engine/energy.hpp"
#include "engine/simulation.hpp"

namespace swish::accuracy {

namespace {

// Particle and ball positions side by side (3 x (n_particles + n_balls)).
Eigen::Matrix3Xd positions(const State& s) {
  Eigen::Matrix3Xd p(3, s.x.cols() + s.bx.cols());
  p << s.x, s.bx;
  return p;
}

double rms(const Eigen::Matrix3Xd& a, const Eigen::Matrix3Xd& b) {
  if (a.cols() != b.cols() || a.cols() == 0) return std::numeric_limits<double>::infinity();
  return std::sqrt((a - b).squaredNorm() / static_cast<double>(a.cols()));
}

// A step that divides the run into whole steps between samples.
double snap(double dt, double seconds, int samples) {
  const double per = seconds / samples;
  const double n = std::max(1.0, std::round(per / dt));
  return per / n;
}

struct Trajectory {
  std::vector<Eigen::Matrix3Xd> samples;
  double energy_start = 0.0, energy_end = 0.0, injected = 0.0;
  bool stable = true;
  double stopped_at = 0.0;
  std::string message;
  std::int64_t evaluations = 0;
  double wall_s = 0.0;
};

Trajectory simulate(const Model& base, Integrator integ, double dt, const StudySpec& spec) {
  Model m = base;
  m.integrator = integ;
  m.dt_s = dt;
  State s = initial_state(m);
  Trajectory t;
  t.energy_start = energy(m, s).total();
  Simulation sim(m, s);
  const auto start = std::chrono::steady_clock::now();
  try {
    for (int k = 1; k <= spec.samples; ++k) {
      sim.run_until(s, spec.seconds * k / spec.samples);
      t.samples.push_back(positions(s));
    }
    // Drift: what the run gained or lost beyond what the thrower put in.
    t.energy_end = energy(m, s).total();
    t.injected = sim.monitor().injected_j();
  } catch (const InstabilityError& e) {
    t.stable = false;
    t.stopped_at = e.t_s;
    t.message = e.what();
  }
  t.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  t.evaluations = sim.profile().derivative_evaluations;
  return t;
}

}  // namespace

Study run_study(const Model& model, const StudySpec& spec) {
  if (spec.dts_s.empty() || spec.integrators.empty()) throw std::invalid_argument("nothing to study");
  Study st;
  const double smallest = *std::min_element(spec.dts_s.begin(), spec.dts_s.end());
  st.reference_dt_s = snap(spec.reference_dt_s > 0 ? spec.reference_dt_s : smallest / 4, spec.seconds, spec.samples);
  const Trajectory ref = simulate(model, Integrator::kRK4, st.reference_dt_s, spec);
  const Trajectory check = simulate(model, Integrator::kRK4, 2 * st.reference_dt_s, spec);
  if (!ref.stable)
    throw std::runtime_error("the reference (RK4 at dt " + std::to_string(st.reference_dt_s) +
                             " s) is not stable: " + ref.message);
  for (std::size_t k = 0; k < ref.samples.size(); ++k)
    st.reference_check_m =
        std::max(st.reference_check_m, k < check.samples.size() ? rms(ref.samples[k], check.samples[k])
                                                                : std::numeric_limits<double>::infinity());
  std::vector<double> errors;
  for (Integrator integ : spec.integrators)
    for (double nominal : spec.dts_s) {
      const double dt = snap(nominal, spec.seconds, spec.samples);
      Run r;
      r.integrator = integ;
      r.dt_s = dt;
      const Trajectory warm = simulate(model, integ, dt, spec);
      r.stable = warm.stable;
      r.stopped_at_s = warm.stopped_at;
      r.message = warm.message;
      r.evaluations_per_s =
          static_cast<double>(warm.evaluations) / (r.stable ? spec.seconds : std::max(warm.stopped_at, dt));
      if (r.stable) {
        for (std::size_t k = 0; k < ref.samples.size(); ++k)
          r.max_sampled_m = std::max(r.max_sampled_m, rms(warm.samples[k], ref.samples[k]));
        r.rms_end_m = rms(warm.samples.back(), ref.samples.back());
        r.energy_error_j = std::abs(warm.energy_end - ref.energy_end);
        r.energy_drift_j = warm.energy_end - warm.energy_start - warm.injected;
        r.wall_s = std::numeric_limits<double>::infinity();
        for (int k = 0; k < spec.repeats; ++k) r.wall_s = std::min(r.wall_s, simulate(model, integ, dt, spec).wall_s);
        if (spec.repeats < 1) r.wall_s = warm.wall_s;
        errors.push_back(r.max_sampled_m);
      }
      st.runs.push_back(r);
    }
  // Far below the errors being measured: below a tenth of the median. Runs
  // whose own error comes near the check are marked in the table instead.
  if (!errors.empty()) {
    std::nth_element(errors.begin(), errors.begin() + static_cast<long>(errors.size() / 2), errors.end());
    st.median_error_m = errors[errors.size() / 2];
  }
  st.reference_converged = !errors.empty() && st.reference_check_m < 0.1 * st.median_error_m;
  return st;
}

double fitted_order(const Study& st, Integrator integ) {
  std::vector<std::pair<double, double>> pts;
  for (const Run& r : st.runs)
    if (r.integrator == integ && r.stable && r.rms_end_m > 100 * st.reference_check_m && r.rms_end_m > 0)
      pts.emplace_back(std::log(r.dt_s), std::log(r.rms_end_m));
  if (pts.size() < 2) return std::numeric_limits<double>::quiet_NaN();
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (auto [x, y] : pts) {
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  const double n = static_cast<double>(pts.size());
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

std::vector<double> parse_dts(const std::string& text) {
  std::vector<double> out;
  try {
    const auto colon = text.find(':');
    if (colon != std::string::npos) {
      const double hi = std::stod(text.substr(0, colon)), lo = std::stod(text.substr(colon + 1));
      // Finite steps of at most 1 s (as simulation.dt_s), at most 100 of them.
      if (!(hi > 0 && lo > 0 && lo <= hi && hi <= 1.0 && std::isfinite(lo))) throw std::invalid_argument("range");
      for (int k = 0; k <= 100; ++k) {
        const double dt = hi * std::pow(10.0, -0.5 * k);
        if (dt < lo * (1 - 1e-9)) break;
        out.push_back(dt);
      }
    } else {
      std::stringstream in(text);
      std::string part;
      while (std::getline(in, part, ',')) {
        std::size_t used = 0;
        const double dt = std::stod(part, &used);
        if (used != part.size() || !(dt > 0 && dt <= 1.0)) throw std::invalid_argument("value");
        out.push_back(dt);
      }
    }
  } catch (const std::logic_error&) {
    throw std::invalid_argument("--dt " + text +
                                ": expected steps from 1 s down, like 0.01,0.001 or a range 1e-2:1e-5 (half-decades)");
  }
  if (out.empty()) throw std::invalid_argument("--dt " + text + ": no steps");
  if (out.size() > 100) throw std::invalid_argument("--dt " + text + ": more than 100 steps");
  return out;
}

void write_csv(const Study& st, const std::string& path) {
  std::ofstream o(path);
  o << "integrator,dt_s,stable,stopped_at_s,rms_end_m,max_sampled_m,energy_error_j,energy_drift_j,wall_s,"
       "evaluations_per_s,message\n"
    << std::setprecision(10);
  for (const Run& r : st.runs) {
    std::string msg = r.message;
    std::replace(msg.begin(), msg.end(), '"', '\'');
    o << integrator_name(r.integrator) << "," << r.dt_s << "," << (r.stable ? 1 : 0) << "," << r.stopped_at_s << ","
      << r.rms_end_m << "," << r.max_sampled_m << "," << r.energy_error_j << "," << r.energy_drift_j << "," << r.wall_s
      << "," << r.evaluations_per_s << ",\"" << msg << "\"\n";
  }
  if (!o) throw std::runtime_error(path + ": cannot write");
}

namespace {
std::string g(double v, int p = 3) {
  std::ostringstream o;
  o << std::setprecision(p) << v;
  return o.str();
}
}  // namespace

void write_markdown(const Study& st, const std::string& scene, const std::string& path) {
  std::ofstream o(path);
  o << "# Accuracy study of " << scene
    << "\n\nEnergy drift: the run's energy at the end less its start and what "
       "thrown balls brought (negative: dissipated).\n\n"
    << "Reference: RK4 at dt " << g(st.reference_dt_s) << " s; against RK4 at twice that step it differs by "
    << g(st.reference_check_m) << " m (RMS), " << (st.reference_converged ? "far below" : "NOT far below")
    << " the median error measured (" << g(st.median_error_m) << " m); errors within 10x of it are marked.\n\n"
    << "| integrator | fitted order | dt (s) | RMS error at end (m) | max over samples (m) | energy error (J) | energy "
       "drift (J) "
       "| wall (ms) | evaluations / s |\n| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
  for (const Run& r : st.runs) {
    const double order = fitted_order(st, r.integrator);
    o << "| " << integrator_name(r.integrator) << " | " << (std::isnan(order) ? std::string("-") : g(order, 2)) << " | "
      << g(r.dt_s) << " | ";
    if (r.stable && r.max_sampled_m < 10 * st.reference_check_m)
      o << g(r.rms_end_m) << " (at the reference's resolution) | " << g(r.max_sampled_m) << " | " << g(r.energy_error_j)
        << " | " << g(r.energy_drift_j) << " | " << g(1000 * r.wall_s) << " | " << g(r.evaluations_per_s) << " |\n";
    else if (r.stable)
      o << g(r.rms_end_m) << " | " << g(r.max_sampled_m) << " | " << g(r.energy_error_j) << " | " << g(r.energy_drift_j)
        << " | " << g(1000 * r.wall_s) << " | " << g(r.evaluations_per_s) << " |\n";
    else {
      // The monitor's symptom, without the remedy (the CSV has all of it).
      std::string why = r.message.substr(0, r.message.find(". Likely cause"));
      std::replace(why.begin(), why.end(), '|', '/');
      o << why << " | | | | | " << g(r.evaluations_per_s) << " |\n";
    }
  }
}

void write_plots(const Study& st, const std::string& title, const std::string& dir) {
  // One data file per integrator: dt, error, wall time (stable runs only).
  std::vector<std::pair<std::string, std::string>> series;
  for (int i = 0; i < kIntegratorCount; ++i) {
    const auto integ = static_cast<Integrator>(i);
    std::ostringstream data;
    int n = 0;
    for (const Run& r : st.runs)
      if (r.integrator == integ && r.stable && r.rms_end_m > 0) {
        data << std::setprecision(10) << r.dt_s << " " << r.rms_end_m << " " << r.wall_s << "\n";
        ++n;
      }
    if (n == 0) continue;
    const std::string file = dir + "/" + integrator_name(integ) + ".dat";
    std::ofstream(file) << data.str();
    const double order = fitted_order(st, integ);
    series.emplace_back(
        file, std::string(integrator_name(integ)) + (std::isnan(order) ? "" : " (order " + g(order, 2) + ")"));
  }
  if (series.empty()) throw std::runtime_error("no stable run to plot");
  const std::string script = dir + "/plots.gp";
  std::ofstream gp(script);
  gp << "set terminal pngcairo size 900,600 font 'Sans,11'\nset logscale xy\nset grid\nset key bottom right\n"
     << "set format x '10^{%L}'\nset format y '10^{%L}'\n";
  auto plot = [&](const std::string& out, const std::string& xlabel, int xcol, bool orders) {
    gp << "set output '" << dir << "/" << out << "'\nset title '" << title << "' noenhanced\nset xlabel '" << xlabel
       << "'\nset ylabel 'RMS position error at the end (m)'\nplot ";
    for (std::size_t k = 0; k < series.size(); ++k) {
      const std::string name = orders ? series[k].second : series[k].second.substr(0, series[k].second.find(" ("));
      gp << (k ? ", " : "") << "'" << series[k].first << "' using " << xcol << ":2 with linespoints lw 2 title '"
         << name << "' noenhanced";
    }
    gp << "\n";
  };
  plot("work_precision.png", "wall time (s)", 3, false);
  plot("convergence.png", "time step dt (s)", 1, true);
  gp.close();
  const std::string cmd = "gnuplot '" + script + "' 2> '" + dir + "/gnuplot.log'";
  if (std::system(cmd.c_str()) != 0)
    throw std::runtime_error("gnuplot failed (is it installed? apt-get install gnuplot-nox); see " + dir +
                             "/gnuplot.log");
}

}  // namespace swish::accuracy
