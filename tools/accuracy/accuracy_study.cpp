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
#include "engine/limits.hpp"
#include "engine/simulation.hpp"
#include "io/process.hpp"

namespace swish::accuracy {

namespace {

std::string g(double v, int p = 3) {
  std::ostringstream o;
  o << std::setprecision(p) << v;
  return o.str();
}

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
  ContactMeasures contact;  // when followed
};

// One run; `follow`: the quantities through contact too, step by step (the
// timed runs leave them out, so that their cost is the simulation's alone).
Trajectory simulate(const Model& base, Integrator integ, double dt, const StudySpec& spec, bool follow) {
  Model m = base;
  m.integrator = integ;
  m.dt_s = dt;
  State s = initial_state(m);
  Trajectory t;
  t.energy_start = energy(m, s).total();
  Simulation sim(m, s);
  ContactFollower follower(m, s);
  const auto start = std::chrono::steady_clock::now();
  try {
    for (int k = 1; k <= spec.samples; ++k) {
      const double until = spec.seconds * k / spec.samples;
      if (follow) {
        while (s.t_s < until - 0.5 * m.dt_s) {
          sim.step(s);
          follower.observe(s);
        }
      } else {
        sim.run_until(s, until);
      }
      t.samples.push_back(positions(s));
    }
    // Drift: what the run gained or lost beyond what the thrower put in.
    t.energy_end = energy(m, s).total();
    t.injected = sim.monitor().injected_j();
    if (follow) t.contact = follower.finish(s, t.energy_start, t.injected, t.energy_end);
  } catch (const InstabilityError& e) {
    t.stable = false;
    t.stopped_at = e.t_s;
    t.message = e.what();
  }
  t.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  t.evaluations = sim.profile().derivative_evaluations;
  return t;
}

double median_of(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

// What the reference measures: which quantities apply to the scene.
std::array<bool, kQuantityCount> applicable(const Model& model, const ContactMeasures& ref) {
  std::array<bool, kQuantityCount> on{};
  const bool touched =
      std::any_of(ref.first_contact_s.begin(), ref.first_contact_s.end(), [](double t) { return !std::isnan(t); });
  on[static_cast<std::size_t>(Quantity::kFirstContactTime)] = touched;
  on[static_cast<std::size_t>(Quantity::kFirstContactPlace)] = touched;
  on[static_cast<std::size_t>(Quantity::kDeepestSag)] = model.n_particles() > 0;
  on[static_cast<std::size_t>(Quantity::kRestHeight)] = !ref.end_height_m.empty();
  on[static_cast<std::size_t>(Quantity::kEnergyLost)] = true;
  return on;
}

// The runs' errors against the reference, and whether the reference has
// converged (in the trajectory and in each quantity), given its check.
void judge(Study& st, const Model& model, const Trajectory& ref, const Trajectory& check,
           const std::vector<const Trajectory*>& warm) {
  st.reference_check_m = 0.0;
  for (std::size_t k = 0; k < ref.samples.size(); ++k)
    st.reference_check_m =
        std::max(st.reference_check_m, k < check.samples.size() ? rms(ref.samples[k], check.samples[k])
                                                                : std::numeric_limits<double>::infinity());
  const std::vector<double> check_q =
      check.stable ? check.contact.errors(ref.contact) : std::vector<double>(kQuantityCount, HUGE_VAL);
  std::vector<double> errors;
  std::array<std::vector<double>, kQuantityCount> q_errors;
  std::size_t next = 0;
  for (std::vector<Run>* runs : {&st.runs, &st.knob})
    for (Run& r : *runs) {
      const Trajectory& t = *warm[next++];
      if (!r.stable) continue;
      r.max_sampled_m = 0.0;
      for (std::size_t k = 0; k < ref.samples.size(); ++k)
        r.max_sampled_m = std::max(r.max_sampled_m, rms(t.samples[k], ref.samples[k]));
      r.rms_end_m = rms(t.samples.back(), ref.samples.back());
      r.energy_error_j = std::abs(t.energy_end - ref.energy_end);
      r.quantity_error = t.contact.errors(ref.contact);
      if (runs == &st.runs) {
        errors.push_back(r.max_sampled_m);
        for (int q = 0; q < kQuantityCount; ++q)
          q_errors[static_cast<std::size_t>(q)].push_back(r.quantity_error[static_cast<std::size_t>(q)]);
      }
    }
  // Far below the errors being measured: below a tenth of the median. Runs
  // whose own error comes near the check are marked in the table instead.
  st.median_error_m = median_of(errors);
  st.reference_converged = !errors.empty() && st.reference_check_m < 0.1 * st.median_error_m;
  const std::array<bool, kQuantityCount> on = applicable(model, ref.contact);
  for (int q = 0; q < kQuantityCount; ++q) {
    QuantityCheck& c = st.quantities[static_cast<std::size_t>(q)];
    c.applies = on[static_cast<std::size_t>(q)];
    c.check = check_q[static_cast<std::size_t>(q)];
    c.median = median_of(q_errors[static_cast<std::size_t>(q)]);
    c.converged = c.applies && std::isfinite(c.check) && (c.check < 0.1 * c.median || c.check == 0.0);
  }
}

bool all_converged(const Study& st) {
  if (!st.reference_converged) return false;
  return std::all_of(st.quantities.begin(), st.quantities.end(),
                     [](const QuantityCheck& c) { return !c.applies || c.converged; });
}

// The study's runs: each once, followed (its errors are judged against the
// reference afterwards), then timed; the followed trajectories are kept.
struct Runs {
  const StudySpec& spec;
  std::vector<Trajectory> warm;

  Run measure(const Model& base, Integrator integ, double dt) {
    Run r;
    r.integrator = integ;
    r.dt_s = dt;
    warm.push_back(simulate(base, integ, dt, spec, true));
    const Trajectory& t = warm.back();
    r.stable = t.stable;
    r.stopped_at_s = t.stopped_at;
    r.message = t.message;
    r.evaluations_per_s = static_cast<double>(t.evaluations) / (r.stable ? spec.seconds : std::max(t.stopped_at, dt));
    if (!r.stable) return r;
    r.energy_drift_j = t.energy_end - t.energy_start - t.injected;
    r.wall_s = std::numeric_limits<double>::infinity();
    for (int k = 0; k < spec.repeats; ++k) r.wall_s = std::min(r.wall_s, simulate(base, integ, dt, spec, false).wall_s);
    if (spec.repeats < 1) r.wall_s = t.wall_s;
    return r;
  }

  // One run of the knob: n iterations a step (local-global's, plain or
  // Chebyshev, or implicit Euler's CG iterations), or n substeps of one.
  Run knob(const Model& model, Integrator integ, int n, bool chebyshev, bool substepping) {
    Model m = model;
    const int substeps = substepping ? n : 1, per_step = substepping ? 1 : n;
    if (integ == Integrator::kLocalGlobal) {
      m.lg_iterations = per_step;
      m.lg_chebyshev = chebyshev;
      m.lg_tolerance_m = 0.0;
    } else {
      m.cg_max_iterations = per_step;
      m.cg_tolerance = 0.0;
    }
    Run r = measure(m, integ, snap(spec.knob_dt_s / substeps, spec.seconds, spec.samples));
    r.iterations = n;
    r.chebyshev = chebyshev;
    r.substeps = substeps;
    r.substepping = substepping;
    return r;
  }
};

// The knob: local-global at its step with n iterations (plain, then
// Chebyshev) against n substeps of one iteration; implicit Euler (when
// studied) with n CG iterations against n substeps of one. Equal n, about
// equal cost.
void run_knob(const Model& model, const StudySpec& spec, Runs& runs, Study& st) {
  for (const Integrator integ : {Integrator::kLocalGlobal, Integrator::kImplicitEuler}) {
    if (std::find(spec.integrators.begin(), spec.integrators.end(), integ) == spec.integrators.end()) continue;
    for (const bool chebyshev : {false, true}) {
      if (chebyshev && integ != Integrator::kLocalGlobal) continue;
      for (const int n : spec.knob_iterations) st.knob.push_back(runs.knob(model, integ, n, chebyshev, false));
    }
    for (const int n : spec.knob_iterations) st.knob.push_back(runs.knob(model, integ, n, false, true));
  }
}

}  // namespace

Study run_study(const Model& model, const StudySpec& spec) {
  if (spec.dts_s.empty() || spec.integrators.empty()) throw std::invalid_argument("nothing to study");
  Study st;
  const double smallest = *std::min_element(spec.dts_s.begin(), spec.dts_s.end());
  st.reference_dt_s = snap(spec.reference_dt_s > 0 ? spec.reference_dt_s : smallest / 4, spec.seconds, spec.samples);
  Trajectory ref = simulate(model, Integrator::kRK4, st.reference_dt_s, spec, true);
  Trajectory check = simulate(model, Integrator::kRK4, 2 * st.reference_dt_s, spec, true);
  if (!ref.stable)
    throw std::runtime_error("the reference (RK4 at dt " + std::to_string(st.reference_dt_s) +
                             " s) is not stable: " + ref.message);
  Runs runs{spec, {}};
  runs.warm.reserve(spec.integrators.size() * spec.dts_s.size() + 5 * spec.knob_iterations.size());
  for (Integrator integ : spec.integrators)
    for (double nominal : spec.dts_s)
      st.runs.push_back(runs.measure(model, integ, snap(nominal, spec.seconds, spec.samples)));
  run_knob(model, spec, runs, st);
  std::vector<const Trajectory*> followed;
  for (const Trajectory& t : runs.warm) followed.push_back(&t);
  judge(st, model, ref, check, followed);
  // Not converged: halve the reference's step (the old reference its check)
  // while the spec allows.
  while (!all_converged(st) && st.refinements < spec.max_refinements) {
    Model finest = model;
    finest.integrator = Integrator::kRK4;
    finest.dt_s = 0.5 * st.reference_dt_s;
    if (run_work(finest, spec.seconds) > kMaxWork) break;  // beyond what a run can finish
    Trajectory finer = simulate(model, Integrator::kRK4, 0.5 * st.reference_dt_s, spec, true);
    if (!finer.stable) break;
    check = std::move(ref);
    ref = std::move(finer);
    st.reference_dt_s *= 0.5;
    ++st.refinements;
    judge(st, model, ref, check, followed);
  }
  return st;
}

std::vector<std::string> unconverged(const Study& st) {
  std::vector<std::string> out;
  const std::string against = "RK4 at dt " + g(st.reference_dt_s) + " s against " + g(2 * st.reference_dt_s) + " s";
  if (!st.reference_converged)
    out.push_back("trajectory: " + against + " differ by " + g(st.reference_check_m) +
                  " m (RMS), not 10x below the median error " + g(st.median_error_m) +
                  " m: with contact a trajectory is not smooth (which knot a ball meets, where an impulse kinks "
                  "it), so its error stops shrinking with the step; the quantities through contact still do");
  for (int q = 0; q < kQuantityCount; ++q) {
    const QuantityCheck& c = st.quantities[static_cast<std::size_t>(q)];
    if (!c.applies || c.converged) continue;
    out.push_back(std::string(quantity_label(static_cast<Quantity>(q))) + ": " + against + " differ by " + g(c.check) +
                  ", not 10x below the median error " + g(c.median) +
                  (std::isfinite(c.check) ? ": the reference's step decides it (a smaller --dt range, or more "
                                            "--refine, gives a finer reference)"
                                          : ": one of the two references has no such event"));
  }
  return out;
}

namespace {

// Least-squares slope of log(error) against log(dt); NaN below two points.
double log_slope(const std::vector<std::pair<double, double>>& pts) {
  if (pts.size() < 2) return std::numeric_limits<double>::quiet_NaN();
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (auto [dt, e] : pts) {
    const double x = std::log(dt), y = std::log(e);
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  const double n = static_cast<double>(pts.size());
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

}  // namespace

double fitted_order(const Study& st, Integrator integ) {
  std::vector<std::pair<double, double>> pts;
  for (const Run& r : st.runs)
    if (r.integrator == integ && r.stable && r.rms_end_m > 10 * st.reference_check_m && r.rms_end_m > 0)
      pts.emplace_back(r.dt_s, r.rms_end_m);
  return log_slope(pts);
}

double fitted_order(const Study& st, Integrator integ, Quantity quantity) {
  const auto q = static_cast<std::size_t>(quantity);
  const QuantityCheck& c = st.quantities[q];
  std::vector<std::pair<double, double>> pts;
  if (!c.applies || !c.converged) return std::numeric_limits<double>::quiet_NaN();
  for (const Run& r : st.runs)
    if (r.integrator == integ && r.stable && r.quantity_error.size() > q) {
      const double e = r.quantity_error[q];
      if (std::isfinite(e) && e > 0 && e > 10 * c.check) pts.emplace_back(r.dt_s, e);
    }
  return log_slope(pts);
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
       "evaluations_per_s,message,iterations,chebyshev,substeps";
  for (int q = 0; q < kQuantityCount; ++q) o << "," << quantity_name(static_cast<Quantity>(q)) << "_error";
  o << "\n" << std::setprecision(10);
  // The dt sweep, then the iterations knob (iterations, chebyshev and substeps empty in the sweep).
  for (const std::vector<Run>* runs : {&st.runs, &st.knob})
    for (const Run& r : *runs) {
      std::string msg = r.message;
      std::replace(msg.begin(), msg.end(), '"', '\'');
      o << integrator_name(r.integrator) << "," << r.dt_s << "," << (r.stable ? 1 : 0) << "," << r.stopped_at_s << ","
        << r.rms_end_m << "," << r.max_sampled_m << "," << r.energy_error_j << "," << r.energy_drift_j << ","
        << r.wall_s << "," << r.evaluations_per_s << ",\"" << msg << "\",";
      if (runs == &st.knob)
        o << r.iterations << "," << (r.chebyshev ? 1 : 0) << "," << r.substeps;
      else
        o << ",,";
      for (int q = 0; q < kQuantityCount; ++q)
        if (static_cast<std::size_t>(q) < r.quantity_error.size())
          o << "," << r.quantity_error[static_cast<std::size_t>(q)];
        else
          o << ",";
      o << "\n";
    }
  if (!o) throw std::runtime_error(path + ": cannot write");
}

namespace {

// The quantities through contact: the reference's check of each, the fitted
// orders, and every run's errors.
void write_contact_markdown(const Study& st, std::ostream& o) {
  std::vector<int> on;
  for (int q = 0; q < kQuantityCount; ++q)
    if (st.quantities[static_cast<std::size_t>(q)].applies) on.push_back(q);
  o << "\n## Through contact\n\nEach quantity is a function of the continuous motion, so its error shrinks with "
       "the step through contact too: a ball's first contact (the first step at which something other than gravity "
       "pushed it harder than gravity does: its time and its centre then), the farthest any knot went from where it "
       "began (the net's deepest sag), the "
       "balls' heights at the end, and the energy lost (what the start and the throws brought, less the end's). "
       "Errors are against the reference; fitted orders over the runs whose error is above 10x the reference's "
       "check.\n\n| quantity | reference check | median error | converged |\n| --- | ---: | ---: | --- |\n";
  for (int q : on) {
    const QuantityCheck& c = st.quantities[static_cast<std::size_t>(q)];
    o << "| " << quantity_label(static_cast<Quantity>(q)) << " | " << g(c.check) << " | " << g(c.median) << " | "
      << (c.converged ? "yes" : "**no**") << " |\n";
  }
  for (const std::string& why : unconverged(st)) o << "\n- " << why;
  o << "\n\n| integrator |";
  for (int q : on) o << " " << quantity_label(static_cast<Quantity>(q)) << ": order |";
  o << "\n| --- |";
  for (std::size_t k = 0; k < on.size(); ++k) o << " ---: |";
  o << "\n";
  std::vector<Integrator> seen;
  for (const Run& r : st.runs)
    if (std::find(seen.begin(), seen.end(), r.integrator) == seen.end()) seen.push_back(r.integrator);
  for (Integrator integ : seen) {
    o << "| " << integrator_name(integ) << " |";
    for (int q : on) {
      const double order = fitted_order(st, integ, static_cast<Quantity>(q));
      o << " " << (std::isnan(order) ? std::string("-") : g(order, 2)) << " |";
    }
    o << "\n";
  }
  o << "\n| integrator | dt (s) |";
  for (int q : on) o << " " << quantity_label(static_cast<Quantity>(q)) << " |";
  o << "\n| --- | ---: |";
  for (std::size_t k = 0; k < on.size(); ++k) o << " ---: |";
  o << "\n";
  for (const Run& r : st.runs) {
    o << "| " << integrator_name(r.integrator) << " | " << g(r.dt_s) << " |";
    for (int q : on)
      o << " "
        << (r.stable && r.quantity_error.size() > static_cast<std::size_t>(q)
                ? g(r.quantity_error[static_cast<std::size_t>(q)])
                : std::string("unstable"))
        << " |";
    o << "\n";
  }
}

}  // namespace

void write_markdown(const Study& st, const std::string& scene, const std::string& path) {
  std::ofstream o(path);
  o << "# Accuracy study of " << scene
    << "\n\n## Trajectory\n\nEnergy drift: the run's energy at the end less its start and what "
       "thrown balls brought (negative: dissipated).\n\n"
    << "Reference: RK4 at dt " << g(st.reference_dt_s) << " s"
    << (st.refinements ? " (the smallest step over 4, halved " + std::to_string(st.refinements) + " times to converge)"
                       : std::string())
    << "; against RK4 at twice that step it differs by " << g(st.reference_check_m) << " m (RMS), "
    << (st.reference_converged ? "far below" : "NOT far below") << " the median error measured ("
    << g(st.median_error_m) << " m); errors within 10x of it are marked.\n\n"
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
  write_contact_markdown(st, o);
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

// text as a gnuplot single-quoted string: a quote inside is doubled.
std::string quoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

// The knob of one integrator: its error against wall time per count n at
// the knob's step, n iterations a step (plain, and Chebyshev for
// local-global) against n substeps of one, each point labelled with n.
// iterations.png for local-global, implicit_iterations.png for implicit Euler.
void plot_knob(const Study& st, Integrator integ, const std::string& title, const std::string& dir, std::ofstream& gp) {
  struct Curve {
    bool chebyshev, substeps;
    const char *file, *title, *colour;
    int point;
  };
  const bool lg = integ == Integrator::kLocalGlobal;
  const std::string unit = lg ? "iteration" : "CG iteration";
  const std::vector<Curve> curves =
      lg ? std::vector<Curve>{{false, false, "local_global_plain.dat", "n iterations", "#E69F00", 7},
                              {true, false, "local_global_chebyshev.dat", "n iterations, Chebyshev", "#0072B2", 5},
                              {false, true, "local_global_substeps.dat", "n substeps of 1 iteration", "#009E73", 9}}
         : std::vector<Curve>{
               {false, false, "implicit_euler_cg.dat", "n CG iterations", "#CC79A7", 11},
               {false, true, "implicit_euler_substeps.dat", "n substeps of 1 CG iteration", "#009E73", 9}};
  int most = 0;
  double dt = 0.0;
  for (const Curve& c : curves) {
    std::ostringstream data;
    for (const Run& r : st.knob)
      if (r.integrator == integ && r.chebyshev == c.chebyshev && r.substepping == c.substeps && r.stable &&
          r.rms_end_m > 0) {
        data << std::setprecision(10) << r.wall_s << " " << r.rms_end_m << " " << r.iterations << "\n";
        most = std::max(most, r.iterations);
        if (!c.substeps) dt = r.dt_s;
      }
    std::ofstream(dir + "/" + c.file) << data.str();
  }
  gp << "set output '" << (lg ? "iterations.png" : "implicit_iterations.png") << "'\nset title "
     << quoted(title + ": " + integrator_name(integ) + " at dt " + g(dt) + " s, n = 1 to " + std::to_string(most) +
               " " + unit + "s a step, or n substeps")
     << " noenhanced\nset xlabel 'wall time (s)'\nset ylabel 'RMS position error at the end (m)'\nplot ";
  for (std::size_t k = 0; k < curves.size(); ++k) {
    const Curve& c = curves[k];
    gp << (k ? ", " : "") << "'" << c.file << "' using 1:2 with linespoints lw 2 pt " << c.point << " lc rgb '"
       << c.colour << "' title '" << c.title << "', '' using 1:2:3 with labels offset 0.8," << (k % 2 ? -0.8 : 0.8)
       << " notitle";
  }
  gp << "\n";
}

// Per integrator with stable runs, its quantities' errors: "dt wall e0 ..
// e4" lines, NaN (which gnuplot leaves out) for an error of 0 or infinity.
std::vector<Integrator> write_contact_series(const Study& st, const std::string& dir) {
  std::vector<Integrator> out;
  for (int i = 0; i < kIntegratorCount; ++i) {
    const auto integ = static_cast<Integrator>(i);
    std::ostringstream data;
    data << std::setprecision(10);
    int n = 0;
    for (const Run& r : st.runs) {
      if (r.integrator != integ || !r.stable || r.quantity_error.size() != kQuantityCount) continue;
      data << r.dt_s << " " << r.wall_s;
      for (double e : r.quantity_error) data << " " << (std::isfinite(e) && e > 0 ? e : std::nan(""));
      data << "\n";
      ++n;
    }
    if (n == 0) continue;
    std::ofstream(dir + "/" + integrator_name(integ) + "_contact.dat") << data.str();
    out.push_back(integ);
  }
  return out;
}

// contact.png (error against dt) and contact_work_precision.png (against
// wall time): a panel per quantity that applies, each integrator's fitted
// order for it in the legend.
void plot_contact(const Study& st, const std::string& title, const std::string& dir, std::ofstream& gp) {
  const std::vector<Integrator> series = write_contact_series(st, dir);
  // The quantities that apply and have an error to draw (all zero: every
  // run agrees with the reference, as the sag of a net that does not move does).
  std::vector<int> on;
  for (int q = 0; q < kQuantityCount; ++q) {
    const auto i = static_cast<std::size_t>(q);
    const bool drawn = std::any_of(st.runs.begin(), st.runs.end(), [i](const Run& r) {
      return r.stable && r.quantity_error.size() > i && std::isfinite(r.quantity_error[i]) && r.quantity_error[i] > 0;
    });
    if (st.quantities[i].applies && drawn) on.push_back(q);
  }
  if (series.empty() || on.empty()) return;
  const int cols = on.size() > 4 ? 3 : 2, rows = (static_cast<int>(on.size()) + cols - 1) / cols;
  for (const bool against_dt : {true, false}) {
    gp << "set terminal pngcairo size " << 520 * cols << "," << 420 * rows << " font 'Sans,10'\nset output '"
       << (against_dt ? "contact.png" : "contact_work_precision.png") << "'\nset multiplot layout " << rows << ","
       << cols << " title " << quoted(title + ": errors through contact, against " + (against_dt ? "dt" : "wall time"))
       << " noenhanced\nset key bottom right font ',8'\nset xlabel '"
       << (against_dt ? "time step dt (s)" : "wall time (s)") << "'\n";
    for (int q : on) {
      const auto quantity = static_cast<Quantity>(q);
      const QuantityCheck& c = st.quantities[static_cast<std::size_t>(q)];
      gp << "set title "
         << quoted(std::string(quantity_label(quantity)) + (c.converged ? "" : ": reference NOT converged"))
         << " noenhanced\nset ylabel 'error'\nplot ";
      for (std::size_t k = 0; k < series.size(); ++k) {
        const int i = static_cast<int>(series[k]);
        const double order = fitted_order(st, series[k], quantity);
        gp << (k ? ", " : "") << "'" << integrator_name(series[k]) << "_contact.dat' using " << (against_dt ? 1 : 2)
           << ":" << 3 + q << " with linespoints lw 2 pt " << kPoint[i] << " lc rgb '" << kColour[i] << "' title '"
           << integrator_name(series[k]) << (std::isnan(order) ? std::string() : " (" + g(order, 2) + ")")
           << "' noenhanced";
      }
      gp << "\n";
    }
    gp << "unset multiplot\n";
  }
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
    gp << "\n";
  };
  plot("work_precision.png", "wall time (s)", 3, false);
  plot("convergence.png", "time step dt (s)", 1, true);
  for (const Integrator integ : {Integrator::kLocalGlobal, Integrator::kImplicitEuler})
    if (std::any_of(st.knob.begin(), st.knob.end(), [integ](const Run& r) { return r.integrator == integ; }))
      plot_knob(st, integ, title, dir, gp);
  plot_contact(st, title, dir, gp);  // last: it sets its own terminal size
  gp.close();
  run_gnuplot(dir);
}

}  // namespace swish::accuracy
