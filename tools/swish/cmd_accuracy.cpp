// swish accuracy SCENE: what each integrator and time step buys in accuracy
// and costs in time, measured against a reference solution.

#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "scene/scene_loader.hpp"
#include "tools/accuracy/accuracy_study.hpp"
#include "tools/swish/commands.hpp"
#include "tools/swish/outputs.hpp"
#include "tools/swish/report.hpp"

namespace swish::cli {

namespace {

struct AccuracyArgs : SceneArgs {
  std::string integrators = "explicit_euler,symplectic_euler,midpoint,rk4,implicit_euler,local_global";
  std::string iterations = "1,2,5,10,20";
  double iterations_dt = 1.0 / 60.0;
  std::string dts = "1e-2:1e-5";
  std::string out = "accuracy";
  double seconds = 1.0;
  int repeats = 3, samples = 10;
  bool force = false;
};

std::vector<Integrator> parse_integrators(const std::string& text) {
  std::vector<Integrator> out;
  std::stringstream in(text);
  std::string part;
  while (std::getline(in, part, ',')) {
    bool found = false;
    for (int i = 0; i < kIntegratorCount; ++i)
      if (part == integrator_name(static_cast<Integrator>(i))) {
        out.push_back(static_cast<Integrator>(i));
        found = true;
      }
    if (!found)
      throw SceneError(
          "--integrators " + text + ": \"" + part +
          "\" is not one of explicit_euler, symplectic_euler, midpoint, rk4, implicit_euler, local_global");
  }
  if (out.empty()) throw SceneError("--integrators: empty list");
  return out;
}

// "1,2,5,10,20" -> counts (each 1 to 10000); "" or "none" -> none.
std::vector<int> parse_iterations(const std::string& text) {
  std::vector<int> out;
  if (text.empty() || text == "none") return out;
  std::stringstream in(text);
  std::string part;
  while (std::getline(in, part, ',')) {
    std::size_t used = 0;
    int n = 0;
    try {
      n = std::stoi(part, &used);
    } catch (const std::logic_error&) {
      used = 0;
    }
    if (used != part.size() || n < 1 || n > 10000)
      throw SceneError("--iterations " + text + ": \"" + part + "\" is not a count from 1 to 10000");
    out.push_back(n);
  }
  return out;
}

}  // namespace

Runner add_accuracy(CLI::App& app) {
  auto a = std::make_shared<AccuracyArgs>();
  CLI::App* cmd =
      app.add_subcommand("accuracy", "Error against cost of integrators and time steps (work-precision study)");
  add_scene_args(*cmd, *a);
  cmd->add_option("--integrators", a->integrators, "Comma-separated integrators (default: all six)");
  cmd->add_option("--iterations", a->iterations,
                  "Local-global's iterations as a second knob: error against cost at --iterations-dt for each "
                  "count, with and without Chebyshev (iterations.png); none to skip; only with local_global")
      ->default_val("1,2,5,10,20");
  cmd->add_option("--iterations-dt", a->iterations_dt, "The step of the iterations knob, s")
      ->check(finite_number(1e-9, 1.0))
      ->default_val(1.0 / 60.0);
  cmd->add_option("--dt", a->dts, "Steps: a list 0.01,0.001 or a range 1e-2:1e-5 in half-decades")
      ->default_val("1e-2:1e-5");
  cmd->add_option("--seconds", a->seconds, "Simulated time of every run, s")
      ->check(finite_number(1e-9, 1e9))
      ->default_val(1.0);
  cmd->add_option("--repeats", a->repeats, "Timed runs after the warm-up; the minimum counts")
      ->check(CLI::Range(1, 100))
      ->default_val(3);
  cmd->add_option("--error-times", a->samples, "Times, evenly over --seconds, at which the errors are measured")
      ->check(CLI::Range(1, 1000))
      ->default_val(10);
  cmd->add_option("-o,--output", a->out, "Folder for runs.csv, table.md, work_precision.png, convergence.png")
      ->default_val("accuracy");
  cmd->add_flag("--force", a->force,
                "Write into an -o folder that is not empty (an earlier study's files are replaced)");
  return [a]() {
    a->apply();
    const Scene scene = load_scene_warned(a->scene, a->set);
    accuracy::StudySpec spec;
    spec.integrators = parse_integrators(a->integrators);
    try {
      spec.dts_s = accuracy::parse_dts(a->dts);
    } catch (const std::invalid_argument& e) {
      throw SceneError(e.what());
    }
    if (std::find(spec.integrators.begin(), spec.integrators.end(), Integrator::kLocalGlobal) != spec.integrators.end())
      spec.knob_iterations = parse_iterations(a->iterations);
    spec.knob_dt_s = a->iterations_dt;
    spec.seconds = a->seconds;
    spec.repeats = a->repeats;
    spec.samples = a->samples;
    // The finest run is the RK4 reference at a quarter of the smallest step.
    Scene finest = scene;
    finest.model.integrator = Integrator::kRK4;
    finest.model.dt_s = *std::min_element(spec.dts_s.begin(), spec.dts_s.end()) / 4;
    check_run_size(finest, spec.seconds, "--dt " + a->dts + " --seconds " + num(a->seconds));
    OutputFolder out("-o", a->out, a->force);
    out.keep();
    std::cerr << "swish accuracy: " << spec.integrators.size() * spec.dts_s.size() + 2 * spec.knob_iterations.size()
              << " runs of " << spec.seconds << " s, and two RK4 references\n";
    const accuracy::Study st = accuracy::run_study(scene.model, spec);
    accuracy::write_csv(st, a->out + "/runs.csv");
    accuracy::write_markdown(st, scene.path, a->out + "/table.md");
    accuracy::write_plots(st, scene.path, a->out);
    std::cout << "reference   RK4 at dt " << st.reference_dt_s << " s; against twice that step it differs by "
              << st.reference_check_m << " m: " << (st.reference_converged ? "converged" : "NOT converged")
              << " (it must be 10x below the median error, " << st.median_error_m << " m)\n";
    for (Integrator integ : spec.integrators) {
      const double order = accuracy::fitted_order(st, integ);
      int unstable = 0;
      for (const auto& r : st.runs) unstable += r.integrator == integ && !r.stable;
      std::cout << std::left << std::setw(18) << integrator_name(integ) << " order "
                << (std::isnan(order) ? std::string("-")
                                      : (std::ostringstream() << std::setprecision(3) << order).str())
                << (unstable ? ", unstable at " + std::to_string(unstable) + " of the steps" : "") << "\n";
    }
    std::cout << "written     " << a->out << "/runs.csv, table.md, work_precision.png, convergence.png"
              << (st.knob.empty() ? "" : ", iterations.png") << "\n";
    if (!st.reference_converged)
      std::cerr << "swish accuracy: warning: the reference has not converged: errors below " << st.reference_check_m
                << " m cannot be told apart (with contact, trajectories are not smooth; "
                   "a smaller --dt range, or a scene without contact, shows the orders)\n";
    return kExitOk;
  };
}

}  // namespace swish::cli
