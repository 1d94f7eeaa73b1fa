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
  int repeats = 3, samples = 10, refine = 2;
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

// The study the options ask for.
accuracy::StudySpec study_spec(const AccuracyArgs& a) {
  accuracy::StudySpec spec;
  spec.integrators = parse_integrators(a.integrators);
  try {
    spec.dts_s = accuracy::parse_dts(a.dts);
  } catch (const std::invalid_argument& e) {
    throw SceneError(e.what());
  }
  const auto studied = [&spec](Integrator integ) {
    return std::find(spec.integrators.begin(), spec.integrators.end(), integ) != spec.integrators.end();
  };
  if (studied(Integrator::kLocalGlobal) || studied(Integrator::kImplicitEuler))
    spec.knob_iterations = parse_iterations(a.iterations);
  spec.knob_dt_s = a.iterations_dt;
  spec.seconds = a.seconds;
  spec.repeats = a.repeats;
  spec.samples = a.samples;
  spec.max_refinements = a.refine;
  return spec;
}

// What the study found, on standard output (its warnings on standard error).
void print_study(const accuracy::Study& st, const accuracy::StudySpec& spec, const std::string& out, bool lg_knob,
                 bool implicit_knob) {
  std::cout << "reference   RK4 at dt " << st.reference_dt_s << " s"
            << (st.refinements ? " (halved " + std::to_string(st.refinements) + " times)" : std::string())
            << "; against twice that step the trajectory differs by " << st.reference_check_m
            << " m: " << (st.reference_converged ? "converged" : "NOT converged")
            << " (it must be 10x below the median error, " << st.median_error_m << " m)\n";
  std::cout << "contact    ";
  for (int q = 0; q < accuracy::kQuantityCount; ++q) {
    const accuracy::QuantityCheck& c = st.quantities[static_cast<std::size_t>(q)];
    if (c.applies)
      std::cout << " " << accuracy::quantity_name(static_cast<accuracy::Quantity>(q))
                << (c.converged ? " converged" : " NOT converged") << ";";
  }
  std::cout << "\n";
  auto order_text = [](double order) {
    return std::isnan(order) ? std::string("-") : (std::ostringstream() << std::setprecision(3) << order).str();
  };
  for (Integrator integ : spec.integrators) {
    int unstable = 0;
    for (const auto& r : st.runs) unstable += r.integrator == integ && !r.stable;
    std::cout << std::left << std::setw(18) << integrator_name(integ) << " order "
              << order_text(accuracy::fitted_order(st, integ)) << "; through contact:";
    for (int q = 0; q < accuracy::kQuantityCount; ++q) {
      const auto quantity = static_cast<accuracy::Quantity>(q);
      if (st.quantities[static_cast<std::size_t>(q)].applies)
        std::cout << " " << accuracy::quantity_name(quantity) << " "
                  << order_text(accuracy::fitted_order(st, integ, quantity));
    }
    std::cout << (unstable ? "; unstable at " + std::to_string(unstable) + " of the steps" : "") << "\n";
  }
  std::cout << "written     " << out
            << "/runs.csv, table.md, work_precision.png, convergence.png, contact.png, contact_work_precision.png"
            << (lg_knob ? ", iterations.png" : "") << (implicit_knob ? ", implicit_iterations.png" : "") << "\n";
  for (const std::string& why : accuracy::unconverged(st))
    std::cerr << "swish accuracy: warning: the reference has not converged in the " << why << "\n";
}

}  // namespace

Runner add_accuracy(CLI::App& app) {
  auto a = std::make_shared<AccuracyArgs>();
  CLI::App* cmd =
      app.add_subcommand("accuracy", "Error against cost of integrators and time steps (work-precision study)");
  add_scene_args(*cmd, *a);
  cmd->add_option("--integrators", a->integrators, "Comma-separated integrators (default: all six)");
  cmd->add_option("--iterations", a->iterations,
                  "Iterations as a second knob, at --iterations-dt: local-global's n iterations (plain and "
                  "Chebyshev) against n substeps of one (iterations.png), implicit Euler's n CG iterations against n "
                  "substeps of one (implicit_iterations.png), error against cost; none to skip; only with "
                  "local_global or implicit_euler")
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
  cmd->add_option("--refine", a->refine,
                  "Times the reference's step (RK4 at a quarter of the smallest --dt) may be halved while it has not "
                  "converged, in the trajectory or a quantity through contact")
      ->check(CLI::Range(0, 6))
      ->default_val(2);
  cmd->add_option("-o,--output", a->out,
                  "Folder for runs.csv, table.md, work_precision.png, convergence.png, contact.png, "
                  "contact_work_precision.png")
      ->default_val("accuracy");
  cmd->add_flag("--force", a->force,
                "Write into an -o folder that is not empty (an earlier study's files are replaced)");
  return [a]() {
    a->apply();
    const Scene scene = load_scene_warned(a->scene, a->set);
    const accuracy::StudySpec spec = study_spec(*a);
    const auto studied = [&spec](Integrator integ) {
      return std::find(spec.integrators.begin(), spec.integrators.end(), integ) != spec.integrators.end();
    };
    // The finest run is the RK4 reference at a quarter of the smallest step.
    Scene finest = scene;
    finest.model.integrator = Integrator::kRK4;
    finest.model.dt_s = *std::min_element(spec.dts_s.begin(), spec.dts_s.end()) / 4;
    check_run_size(finest, spec.seconds, "--dt " + a->dts + " --seconds " + num(a->seconds));
    OutputFolder out("-o", a->out, a->force);
    out.keep();
    const bool lg_knob = studied(Integrator::kLocalGlobal) && !spec.knob_iterations.empty();
    const bool implicit_knob = studied(Integrator::kImplicitEuler) && !spec.knob_iterations.empty();
    std::cerr << "swish accuracy: "
              << spec.integrators.size() * spec.dts_s.size() +
                     (3 * lg_knob + 2 * implicit_knob) * spec.knob_iterations.size()
              << " runs of " << spec.seconds << " s, and two RK4 references (up to " << a->refine
              << " more if they differ)\n";
    const accuracy::Study st = accuracy::run_study(scene.model, spec);
    accuracy::write_csv(st, a->out + "/runs.csv");
    accuracy::write_markdown(st, scene.path, a->out + "/table.md");
    accuracy::write_plots(st, scene.path, a->out);
    print_study(st, spec, a->out, lg_knob, implicit_knob);
    return kExitOk;
  };
}

}  // namespace swish::cli
