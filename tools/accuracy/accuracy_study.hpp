#pragma once
// What accuracy costs in time: a scene run under each integrator at each time
// step, measured against a reference solution (RK4 at a step well below the
// smallest tested), with the cost of each run.

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "engine/model.hpp"
#include "tools/accuracy/contact_measures.hpp"

namespace swish::accuracy {

struct StudySpec {
  std::vector<Integrator> integrators;
  std::vector<double> dts_s;    // nominal steps; each is snapped so that sample times fall on steps
  double seconds = 1.0;         // simulated time of every run
  int samples = 10;             // times at which errors are sampled (the last is the end)
  int repeats = 3;              // timed runs after the warm-up; the minimum counts
  double reference_dt_s = 0.0;  // 0: a quarter of the smallest tested step
  // Times the reference's step may be halved while it has not converged (in
  // the trajectory or a quantity through contact that applies).
  int max_refinements = 2;
  // Local-global's iterations as a second knob: at the fixed step knob_dt_s,
  // each of these counts with and without Chebyshev (empty: none).
  // Against each count n, n substeps of one iteration; and, when implicit
  // Euler is studied, the same for its CG iterations.
  std::vector<int> knob_iterations;
  double knob_dt_s = 1.0 / 60.0;
};

struct Run {
  Integrator integrator;
  int iterations = 0;        // the knob's count n (local-global's or the CG's iterations; 0 in the dt sweep)
  bool chebyshev = false;    // the knob's runs: with Chebyshev
  int substeps = 1;          // the knob's runs: the knob's step taken as this many substeps ...
  bool substepping = false;  // ... of one iteration each (the substeps series, n = 1 included)
  double dt_s = 0.0;
  bool stable = true;
  double stopped_at_s = 0.0;       // when the stability monitor stopped it
  std::string message;             // the monitor's diagnosis
  double rms_end_m = 0.0;          // RMS position error of particles and balls at the end
  double max_sampled_m = 0.0;      // largest RMS error over the sampled times
  double energy_error_j = 0.0;     // |E_end - E_end of the reference|
  double energy_drift_j = 0.0;     // E_end - E_start of this run, less what thrown balls brought
  double wall_s = 0.0;             // minimum over the timed runs
  double evaluations_per_s = 0.0;  // derivative evaluations per simulated second
  // Per Quantity (contact_measures.hpp), |this run's - the reference's|; empty when unstable.
  std::vector<double> quantity_error;
};

// Whether the reference has converged in one quantity: its value at the
// reference's step against twice that step, 10x below the runs' median error.
struct QuantityCheck {
  bool applies = false;  // the scene has what it measures (a contact, a net, a ball)
  double check = 0.0;    // |reference at dt - at 2 dt|
  double median = 0.0;   // median of the stable runs' errors
  bool converged = false;
};

struct Study {
  double reference_dt_s = 0.0;
  double reference_check_m = 0.0;    // RMS (over samples) between references at dt and 2 dt
  double median_error_m = 0.0;       // median of the runs' largest sampled errors
  bool reference_converged = false;  // check 10x below that median
  int refinements = 0;               // times the reference's step was halved to converge
  std::array<QuantityCheck, kQuantityCount> quantities{};
  std::vector<Run> runs;
  std::vector<Run> knob;  // local-global at knob_dt_s, per iteration count, plain then Chebyshev
};

// Runs the study on `model` (its integrator and dt are replaced per run).
Study run_study(const Model& model, const StudySpec& spec);

// Least-squares slope of log(rms_end) against log(dt) over the stable runs of
// one integrator whose error is above 10x the reference's check (NaN if < 2).
double fitted_order(const Study& study, Integrator integrator);
// The same for one quantity through contact: over the runs whose error in it
// is more than 10x the reference's check (NaN if fewer than 2 such runs, or
// the quantity does not apply or has not converged).
double fitted_order(const Study& study, Integrator integrator, Quantity quantity);
// Why the reference has not converged, one line per quantity (the
// trajectory first) that has not; empty when all have.
std::vector<std::string> unconverged(const Study& study);

// "1e-2:1e-5" (half-decades) or "0.01,0.001" -> steps; throws std::invalid_argument.
std::vector<double> parse_dts(const std::string& text);

void write_csv(const Study& study, const std::string& path);
void write_markdown(const Study& study, const std::string& scene, const std::string& path);
// Work-precision (error against wall time) and convergence (error against
// dt, fitted orders in the legend, and a cross where each integrator became
// unstable) plots of the trajectory; contact.png and
// contact_work_precision.png, a panel per quantity through contact that
// applies (its error against dt and against wall time, each integrator's
// fitted order in the legend); and, when the study has the iterations knob,
// iterations.png (local-global's error against wall time per iteration
// count, plain and Chebyshev), as PNG, by gnuplot.
void write_plots(const Study& study, const std::string& title, const std::string& dir);

}  // namespace swish::accuracy
