// swish simulate SCENE: run headless, print time, steps, hash and energies,
// optionally write a CSV trajectory of chosen particles and balls.

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "engine/energy.hpp"
#include "engine/simulation.hpp"
#include "io/text_io.hpp"
#include "render/scene_assets.hpp"
#include "scene/scene_loader.hpp"
#include "tools/swish/commands.hpp"
#include "tools/swish/outputs.hpp"
#include "tools/swish/progress.hpp"
#include "tools/swish/report.hpp"

namespace swish::cli {

namespace {

struct SimulateArgs : SceneArgs {
  double seconds = -1.0;
  std::string csv;
  std::vector<std::string> trace;
  int every = 10;
  bool quiet = false;
};

// One thing the CSV follows: a particle, a ball, or the energies.
struct Traced {
  enum Kind { kParticle, kBall, kEnergy } kind;
  Eigen::Index index;
  std::string name;
};

std::vector<Traced> parse_traces(const std::vector<std::string>& specs, const Model& m) {
  std::vector<Traced> out;
  for (const std::string& s : specs) {
    if (s == "energy") {
      out.push_back({Traced::kEnergy, 0, "energy"});
      continue;
    }
    const auto colon = s.find(':');
    const std::string kind = s.substr(0, colon);
    if (colon == std::string::npos || (kind != "particle" && kind != "ball"))
      throw SceneError("--trace " + s + ": expected particle:N, ball:N or energy");
    long n = -1;
    try {
      std::size_t used = 0;
      n = std::stol(s.substr(colon + 1), &used);
      if (used != s.size() - colon - 1) n = -1;
    } catch (const std::exception&) {
    }
    const long limit = kind == "ball" ? static_cast<long>(m.throws.size()) : static_cast<long>(m.n_particles());
    if (n < 0 || n >= limit)
      throw SceneError("--trace " + s + ": " + kind + " index must be in 0.." + std::to_string(limit - 1));
    out.push_back({kind == "ball" ? Traced::kBall : Traced::kParticle, n, kind + std::to_string(n)});
  }
  return out;
}

// Writes the CSV whole (io::WholeFile): it gets its name only when the
// run ends well, so a failed or interrupted run never leaves a half file or
// replaces a good one.
class CsvTrajectory {
 public:
  CsvTrajectory(const std::string& path, std::vector<Traced> traced, const Model& m)
      : file_(path), traced_(std::move(traced)), model_(m) {
    out_ << "t_s";
    for (const auto& t : traced_)
      if (t.kind == Traced::kEnergy)
        out_ << ",kinetic_j,gravitational_j,spring_j,total_j";
      else
        out_ << "," << t.name << "_x," << t.name << "_y," << t.name << "_z";
    out_ << "\n" << std::setprecision(17);
  }
  void row(const State& s) {
    out_ << s.t_s;
    for (const auto& t : traced_) {
      if (t.kind == Traced::kEnergy) {
        const Energy e = energy(model_, s);
        out_ << "," << e.kinetic_j << "," << e.gravitational_j << "," << e.spring_j << "," << e.total();
        continue;
      }
      if (t.kind == Traced::kBall && t.index >= s.n_balls()) {
        out_ << ",,,";
        continue;
      }
      const auto& m = t.kind == Traced::kBall ? s.bx : s.x;
      out_ << "," << m(0, t.index) << "," << m(1, t.index) << "," << m(2, t.index);
    }
    out_ << "\n";
    if (out_.tellp() > (1 << 20)) flush();
  }
  void commit() {
    flush();
    file_.commit();
  }

 private:
  void flush() {
    file_.write(out_.str());
    out_.str("");
  }
  io::WholeFile file_;
  std::vector<Traced> traced_;
  const Model& model_;
  std::ostringstream out_;
};

void print_summary(const Model& m, const State& s, double wall_s, const Simulation& sim) {
  const Energy e = energy(m, s);
  std::ostringstream hash;
  hash << std::hex << std::setw(16) << std::setfill('0') << state_hash(s);
  const double steps = static_cast<double>(s.steps);
  std::cout << "simulated   " << std::fixed << std::setprecision(3) << s.t_s << " s in " << s.steps << " steps ("
            << integrator_name(m.integrator) << ", dt " << num(m.dt_s) << " s)\n";
  std::cout << "wall        " << std::setprecision(3) << wall_s << " s (" << std::setprecision(0)
            << (wall_s > 0 ? steps / wall_s : 0.0) << " steps/s, " << std::setprecision(2)
            << (wall_s > 0 ? s.t_s / wall_s : 0.0) << " simulated s per wall s)\n";
  std::cout << "hash        " << hash.str() << "\n";
  std::cout << std::setprecision(6) << "energy      kinetic " << e.kinetic_j << " J, gravitational "
            << e.gravitational_j << " J, spring " << e.spring_j << " J, total " << e.total() << " J\n";
  std::cout << "balls       " << s.n_balls() << " in the scene";
  for (Eigen::Index b = 0; b < s.n_balls() && b < 4; ++b)
    std::cout << (b ? "; " : ": ") << "ball " << b << " at (" << std::setprecision(3) << s.bx(0, b) << ", "
              << s.bx(1, b) << ", " << s.bx(2, b) << ") m, " << s.bv.col(b).norm() << " m/s";
  std::cout << "\n";
  std::cout << "work        " << sim.profile().derivative_evaluations << " derivative evaluations";
  if (sim.profile().cg_iterations) std::cout << ", " << sim.profile().cg_iterations << " CG iterations";
  if (sim.profile().solver_iterations)
    std::cout << ", " << sim.profile().solver_iterations << " local-global iterations";
  std::cout << ", " << sim.profile().contacts << " contact responses";
  if (sim.profile().rescues > 0)
    std::cout << ", " << sim.profile().rescues << " balls put back on their side of the net";
  if (sim.profile().split_steps > 0)
    std::cout << ", " << sim.profile().split_steps << " implicit steps halved (the net moved too far for one)";
  std::cout << "\n";
  std::cout.unsetf(std::ios::floatfield);
}

}  // namespace

Runner add_simulate(CLI::App& app) {
  auto a = std::make_shared<SimulateArgs>();
  CLI::App* cmd = app.add_subcommand("simulate", "Run a scene headless; print time, steps, state hash and energies");
  add_scene_args(*cmd, *a);
  cmd->add_option("--seconds", a->seconds, "Simulated time, s (default: the scene's simulation.duration_s)")
      ->check(finite_number(0.0, 1e9));
  cmd->add_option("--csv", a->csv, "Write a CSV trajectory of the --trace'd particles and balls to this file");
  cmd->add_option("--trace", a->trace, "What the CSV follows: particle:N, ball:N or energy (repeatable)")
      ->type_name("WHAT");
  cmd->add_option("--every", a->every, "CSV row every this many steps")->check(CLI::PositiveNumber)->default_val(10);
  cmd->add_flag("-q,--quiet", a->quiet, "No progress bar");
  return [a]() {
    a->apply();
    const Scene scene = load_scene_warned(a->scene, a->set);
    const Model& m = scene.model;
    const double seconds = a->seconds >= 0 ? a->seconds : scene.duration_s;
    check_run_size(scene, seconds, a->seconds >= 0 ? "--seconds " + num(a->seconds) : "");
    render::load_scene_assets(scene);
    const std::vector<Traced> traced = parse_traces(a->trace, m);
    if (!a->csv.empty() && traced.empty()) throw SceneError("--csv " + a->csv + ": say what to follow with --trace");
    if (a->csv.empty() && !traced.empty())
      throw SceneError("--trace " + a->trace.front() + ": needs --csv FILE to write to");
    if (!a->csv.empty()) check_output_file("--csv", a->csv);
    std::unique_ptr<CsvTrajectory> csv;
    if (!a->csv.empty()) csv = std::make_unique<CsvTrajectory>(a->csv, traced, m);

    State s = initial_state(m);
    Simulation sim(m, s);
    Progress progress("simulate", seconds, "s");
    if (csv) csv->row(s);
    const auto start = std::chrono::steady_clock::now();
    auto wall = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
    try {
      while (s.t_s < seconds - 0.5 * m.dt_s) {
        sim.step(s);
        if (csv && s.steps % a->every == 0) csv->row(s);
        if (!a->quiet && (s.steps & 255) == 0) progress.update(s.t_s);
      }
    } catch (const std::exception&) {
      progress.finish();
      if (csv) std::cerr << "swish simulate: no trajectory written (" << a->csv << " left as it was)\n";
      throw;
    }
    progress.finish();
    if (csv) csv->commit();
    print_summary(m, s, wall(), sim);
    return kExitOk;
  };
}

}  // namespace swish::cli
