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
#include "io/process.hpp"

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
  // One run measured against the reference: its errors, energy and cost.
  auto measure = [&](const Model& base, Integrator integ, double dt) {
    Run r;
    r.integrator = integ;
    r.dt_s = dt;
    const Trajectory warm = simulate(base, integ, dt, spec);
    r.stable = warm.stable;
    r.stopped_at_s = warm.stopped_at;
    r.message = warm.message;
    r.evaluations_per_s =
        static_cast<double>(warm.evaluations) / (r.stable ? spec.seconds : std::max(warm.stopped_at, dt));
    if (!r.stable) return r;
    for (std::size_t k = 0; k < ref.samples.size(); ++k)
      r.max_sampled_m = std::max(r.max_sampled_m, rms(warm.samples[k], ref.samples[k]));
    r.rms_end_m = rms(warm.samples.back(), ref.samples.back());
    r.energy_error_j = std::abs(warm.energy_end - ref.energy_end);
    r.energy_drift_j = warm.energy_end - warm.energy_start - warm.injected;
    r.wall_s = std::numeric_limits<double>::infinity();
    for (int k = 0; k < spec.repeats; ++k) r.wall_s = std::min(r.wall_s, simulate(base, integ, dt, spec).wall_s);
    if (spec.repeats < 1) r.wall_s = warm.wall_s;
    return r;
  };
  for (Integrator integ : spec.integrators)
    for (double nominal : spec.dts_s) {
      st.runs.push_back(measure(model, integ, snap(nominal, spec.seconds, spec.samples)));
      if (st.runs.back().stable) errors.push_back(st.runs.back().max_sampled_m);
    }
  for (bool chebyshev : {false, true})
    for (int iterations : spec.knob_iterations) {
      Model m = model;
      m.lg_iterations = iterations;
      m.lg_chebyshev = chebyshev;
      st.knob.push_back(measure(m, Integrator::kLocalGlobal, snap(spec.knob_dt_s, spec.seconds, spec.samples)));
      st.knob.back().iterations = iterations;
      st.knob.back().chebyshev = chebyshev;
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
       "evaluations_per_s,message,iterations,chebyshev\n"
    << std::setprecision(10);
  // The dt sweep, then the iterations knob (iterations and chebyshev empty in the sweep).
  for (const std::vector<Run>* runs : {&st.runs, &st.knob})
    for (const Run& r : *runs) {
      std::string msg = r.message;
      std::replace(msg.begin(), msg.end(), '"', '\'');
      o << integrator_name(r.integrator) << "," << r.dt_s << "," << (r.stable ? 1 : 0) << "," << r.stopped_at_s << ","
        << r.rms_end_m << "," << r.max_sampled_m << "," << r.energy_error_j << "," << r.energy_drift_j << ","
        << r.wall_s << "," << r.evaluations_per_s << ",\"" << msg << "\",";
      if (runs == &st.knob) o << r.iterations << "," << (r.chebyshev ? 1 : 0);
      o << ",\n";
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

namespace {

// Six colours that stay apart on white (Okabe and Ito's, without the yellow),
// and a point shape each: one per integrator, in Integrator order.
constexpr const char* kColour[kIntegratorCount] = {"#D55E00", "#0072B2", "#009E73", "#000000", "#CC79A7", "#E69F00"};
constexpr int kPoint[kIntegratorCount] = {7, 5, 9, 13, 11, 15};

struct Series {
  Integrator integrator;
  std::string file, title;
};

// Per integrator with stable runs: its data file (dt, error, wall time).
std::vector<Series> write_series(const Study& st, const std::string& dir) {
  std::vector<Series> series;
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
    const std::string file = std::string(integrator_name(integ)) + ".dat";
    std::ofstream(dir + "/" + file) << data.str();
    const double order = fitted_order(st, integ);
    series.push_back(
        {integ, file, std::string(integrator_name(integ)) + (std::isnan(order) ? "" : " (order " + g(order, 2) + ")")});
  }
  return series;
}

// Where each integrator became unstable: the smallest unstable step above its
// stable ones, at the height of its curve's end there (its error at the
// largest stable step), as "x y" lines for a cross.
std::string instability_marks(const Study& st, Integrator integ) {
  double largest_stable = 0.0, error_there = 0.0, unstable = std::numeric_limits<double>::infinity();
  for (const Run& r : st.runs)
    if (r.integrator == integ && r.stable && r.rms_end_m > 0 && r.dt_s > largest_stable) {
      largest_stable = r.dt_s;
      error_there = r.rms_end_m;
    }
  for (const Run& r : st.runs)
    if (r.integrator == integ && !r.stable && r.dt_s > largest_stable) unstable = std::min(unstable, r.dt_s);
  if (!std::isfinite(unstable) || largest_stable == 0.0) return "";
  std::ostringstream o;
  o << std::setprecision(10) << unstable << " " << error_there << "\n";
  return o.str();
}

// Thin reference lines of order 1, 2 and 4 through the middle of the data.
std::string reference_slopes(const Study& st) {
  double lx = 0.0, ly = 0.0;
  int n = 0;
  for (const Run& r : st.runs)
    if (r.stable && r.rms_end_m > 0) {
      lx += std::log(r.dt_s);
      ly += std::log(r.rms_end_m);
      ++n;
    }
  if (n == 0) return "";
  const double x0 = std::exp(lx / n), y0 = std::exp(ly / n);
  std::ostringstream o;
  o << std::setprecision(10);
  for (int p : {1, 2, 4})
    o << ", " << y0 / std::pow(x0, p) << " * x**" << p << " with lines lw 1 dt 2 lc rgb '#9A9A9A' title 'order " << p
      << "'";
  return o.str();
}

// text as a gnuplot single-quoted string: a quote inside is doubled.
std::string quoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

// Local-global's error against wall time per iteration count at the knob's
// step, plain and Chebyshev, each point labelled with its count.
void plot_knob(const Study& st, const std::string& title, const std::string& dir, std::ofstream& gp) {
  std::string files[2];
  for (int c = 0; c < 2; ++c) {
    std::ostringstream data;
    for (const Run& r : st.knob)
      if (r.chebyshev == (c == 1) && r.stable && r.rms_end_m > 0)
        data << std::setprecision(10) << r.wall_s << " " << r.rms_end_m << " " << r.iterations << "\n";
    files[c] = std::string("local_global_") + (c ? "chebyshev" : "plain") + ".dat";
    std::ofstream(dir + "/" + files[c]) << data.str();
  }
  const double dt = st.knob.empty() ? 0.0 : st.knob.front().dt_s;
  gp << "set output 'iterations.png'\nset title "
     << quoted(title + ": local-global at dt " + g(dt) + " s, 1 to " + std::to_string(st.knob.back().iterations) +
               " iterations")
     << " noenhanced\nset xlabel 'wall time (s)'\n"
     << "set ylabel 'RMS position error at the end (m)'\nplot '" << files[0]
     << "' using 1:2 with linespoints lw 2 pt 7 lc rgb '#E69F00' title 'plain', '' using 1:2:3 with labels "
        "offset 0.8,0.8 notitle, '"
     << files[1] << "' using 1:2 with linespoints lw 2 pt 5 lc rgb '#0072B2' title 'Chebyshev', '' using 1:2:3 with "
     << "labels offset 0.8,-0.8 notitle\n";
}

// gnuplot on dir/plots.gp, run in dir (the script names its files relative
// to it, so the folder can be moved and its plots redrawn), its messages in
// dir/gnuplot.log. No shell: any folder name is safe.
void run_gnuplot(const std::string& dir) {
  const std::string gnuplot = io::find_program("gnuplot");
  if (gnuplot.empty()) throw std::runtime_error("gnuplot not found on PATH (apt-get install gnuplot-nox)");
  const io::Finished done = io::run_to_end({gnuplot, "-e", "cd " + quoted(dir), "plots.gp"});
  std::ofstream(dir + "/gnuplot.log") << done.stderr_text;
  if (done.code != 0)
    throw std::runtime_error("gnuplot failed (exit " + std::to_string(done.code) + "); see " + dir + "/gnuplot.log");
}

}  // namespace

void write_plots(const Study& st, const std::string& title, const std::string& dir) {
  const std::vector<Series> series = write_series(st, dir);
  if (series.empty()) throw std::runtime_error("no stable run to plot");
  const std::string script = dir + "/plots.gp";
  std::ofstream gp(script);
  gp << "set terminal pngcairo size 900,600 font 'Sans,11'\nset logscale xy\nset grid\nset key bottom right\n"
     << "set format x '10^{%L}'\nset format y '10^{%L}'\n";
  bool marked = false;  // the first cross carries the legend's entry
  auto plot = [&](const std::string& out, const std::string& xlabel, int xcol, bool convergence) {
    gp << "set output '" << out << "'\nset title " << quoted(title) << " noenhanced\nset xlabel '" << xlabel
       << "'\nset ylabel 'RMS position error at the end (m)'\nplot ";
    for (std::size_t k = 0; k < series.size(); ++k) {
      const Series& s = series[k];
      const int i = static_cast<int>(s.integrator);
      const std::string name = convergence ? s.title : s.title.substr(0, s.title.find(" ("));
      gp << (k ? ", " : "") << "'" << s.file << "' using " << xcol << ":2 with linespoints lw 2 pt " << kPoint[i]
         << " lc rgb '" << kColour[i] << "' title '" << name << "' noenhanced";
      const std::string mark = convergence ? instability_marks(st, s.integrator) : "";
      if (!mark.empty()) {
        const std::string file = std::string(integrator_name(s.integrator)) + "_unstable.dat";
        std::ofstream(dir + "/" + file) << mark;
        gp << ", '" << file << "' using 1:2 with points pt 2 ps 2.5 lw 2 lc rgb '" << kColour[i] << "' "
           << (marked ? "notitle" : "title 'unstable from here'");
        marked = true;
      }
    }
    if (convergence) gp << reference_slopes(st);
    gp << "\n";
  };
  plot("work_precision.png", "wall time (s)", 3, false);
  plot("convergence.png", "time step dt (s)", 1, true);
  if (!st.knob.empty()) plot_knob(st, title, dir, gp);
  gp.close();
  run_gnuplot(dir);
}

}  // namespace swish::accuracy
