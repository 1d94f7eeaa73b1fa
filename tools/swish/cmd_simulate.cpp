// swish simulate SCENE: run headless, print time, steps, hash and energies,
// optionally write a CSV trajectory of chosen particles and balls.

#include <algorithm>
#include <charconv>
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
  bool operator==(const Traced& o) const { return kind == o.kind && index == o.index; }
};

// particle:N, ball:N, particles (every knot), balls (every ball), energy;
// each thing once, in the order first asked for.
std::vector<Traced> parse_traces(const std::vector<std::string>& specs, const Model& m) {
  std::vector<Traced> out;
  auto add = [&](Traced t) {
    if (std::find(out.begin(), out.end(), t) == out.end()) out.push_back(std::move(t));
  };
  for (const std::string& s : specs) {
    if (s == "energy") {
      add({Traced::kEnergy, 0, "energy"});
      continue;
    }
    if (s == "particles" || s == "balls") {
      const bool balls = s == "balls";
      const auto n = static_cast<Eigen::Index>(balls ? m.throws.size() : m.n_particles());
      for (Eigen::Index i = 0; i < n; ++i)
        add({balls ? Traced::kBall : Traced::kParticle, i, (balls ? "ball" : "particle") + std::to_string(i)});
      continue;
    }
    const auto colon = s.find(':');
    const std::string kind = s.substr(0, colon);
    if (colon == std::string::npos || (kind != "particle" && kind != "ball"))
      throw SceneError("--trace " + s + ": expected particle:N, ball:N, particles, balls or energy");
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
    add({kind == "ball" ? Traced::kBall : Traced::kParticle, n, kind + std::to_string(n)});
  }
  return out;
}

// The shortest text that reads back as the same double ("2.56", "1e-05").
void put(std::string& out, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

// A comma and the number: one CSV field after the first.
void field(std::string& out, double v) {
  out += ',';
  put(out, v);
}

// The CSV, one row per sampled time, units in every column's name; to a file
// written whole (io::WholeFile: it gets its name only when the run ends well,
// so a failed or interrupted run never leaves a half file or replaces a good
// one), or to standard output ("-") as it goes.
class CsvTrajectory {
 public:
  CsvTrajectory(const std::string& path, std::vector<Traced> traced, const Model& m)
      : traced_(std::move(traced)), model_(m) {
    if (path != "-") file_ = std::make_unique<io::WholeFile>(path);
    out_ = "t_s";
    for (const auto& t : traced_) {
      if (t.kind == Traced::kEnergy) {
        out_ += ",kinetic_j,gravitational_j,spring_j,total_j";
        continue;
      }
      for (const char* c : {"_x_m", "_y_m", "_z_m", "_vx_m_s", "_vy_m_s", "_vz_m_s"}) out_ += "," + t.name + c;
      if (t.kind == Traced::kBall)
        for (const char* c : {"_wx_rad_s", "_wy_rad_s", "_wz_rad_s", "_qw", "_qx", "_qy", "_qz"})
          out_ += "," + t.name + c;
    }
    out_ += "\n";
  }
  void row(const State& s) {
    // The time as the steps taken times dt: exact where dt is.
    put(out_, static_cast<double>(s.steps) * model_.dt_s);
    for (const auto& t : traced_) {
      if (t.kind == Traced::kEnergy) {
        const Energy e = energy(model_, s);
        for (double v : {e.kinetic_j, e.gravitational_j, e.spring_j, e.total()}) field(out_, v);
        continue;
      }
      const bool ball = t.kind == Traced::kBall;
      if (ball && t.index >= s.n_balls()) {  // not thrown yet
        out_ += ",,,,,,,,,,,,,";
        continue;
      }
      const auto& x = ball ? s.bx : s.x;
      const auto& v = ball ? s.bv : s.v;
      for (int k = 0; k < 3; ++k) field(out_, x(k, t.index));
      for (int k = 0; k < 3; ++k) field(out_, v(k, t.index));
      if (ball) {
        for (int k = 0; k < 3; ++k) field(out_, s.bw(k, t.index));
        for (int k = 0; k < 4; ++k) field(out_, s.bq(k, t.index));
      }
    }
    out_ += '\n';
    if (out_.size() > (1u << 20)) flush();
  }
  void commit() {
    flush();
    if (file_) file_->commit();
    std::cout.flush();
  }
  bool to_stdout() const { return !file_; }

 private:
  void flush() {
    if (file_)
      file_->write(out_);
    else
      std::cout << out_;
    out_.clear();
  }
  std::unique_ptr<io::WholeFile> file_;
  std::vector<Traced> traced_;
  const Model& model_;
  std::string out_;
};

void print_summary(std::ostream& out, const Model& m, const State& s, double wall_s, const Simulation& sim) {
  const Energy e = energy(m, s);
  std::ostringstream hash;
  hash << std::hex << std::setw(16) << std::setfill('0') << state_hash(s);
  const double steps = static_cast<double>(s.steps);
  out << "simulated   " << std::fixed << std::setprecision(3) << s.t_s << " s in " << s.steps << " steps ("
      << integrator_name(m.integrator) << ", dt " << num(m.dt_s) << " s)\n";
  out << "wall        " << std::setprecision(3) << wall_s << " s (" << std::setprecision(0)
      << (wall_s > 0 ? steps / wall_s : 0.0) << " steps/s, " << std::setprecision(2)
      << (wall_s > 0 ? s.t_s / wall_s : 0.0) << " simulated s per wall s)\n";
  out << "hash        " << hash.str() << "\n";
  out << std::setprecision(6) << "energy      kinetic " << e.kinetic_j << " J, gravitational " << e.gravitational_j
      << " J, spring " << e.spring_j << " J, total " << e.total() << " J\n";
  out << "balls       " << s.n_balls() << " in the scene";
  for (Eigen::Index b = 0; b < s.n_balls() && b < 4; ++b)
    out << (b ? "; " : ": ") << "ball " << b << " at (" << std::setprecision(3) << s.bx(0, b) << ", " << s.bx(1, b)
        << ", " << s.bx(2, b) << ") m, " << s.bv.col(b).norm() << " m/s";
  out << "\n";
  out << "work        " << sim.profile().derivative_evaluations << " derivative evaluations";
  if (sim.profile().cg_iterations) out << ", " << sim.profile().cg_iterations << " CG iterations";
  if (sim.profile().solver_iterations) out << ", " << sim.profile().solver_iterations << " local-global iterations";
  out << ", " << sim.profile().contacts << " contact responses";
  if (sim.profile().rescues > 0) out << ", " << sim.profile().rescues << " balls put back on their side of the net";
  if (sim.profile().split_steps > 0)
    out << ", " << sim.profile().split_steps << " implicit steps halved (the net moved too far for one)";
  out << "\n";
  out.unsetf(std::ios::floatfield);
}

}  // namespace

Runner add_simulate(CLI::App& app) {
  auto a = std::make_shared<SimulateArgs>();
  CLI::App* cmd = app.add_subcommand("simulate", "Run a scene headless; print time, steps, state hash and energies");
  add_scene_args(*cmd, *a);
  cmd->add_option("--seconds", a->seconds, "Simulated time, s (default: the scene's simulation.duration_s)")
      ->check(finite_number(0.0, 1e9));
  cmd->add_option("--csv", a->csv,
                  "Write a CSV trajectory of what --trace follows to this file (written whole when the run ends "
                  "well), or to standard output with -, the summary then going to standard error");
  cmd->add_option("--trace", a->trace,
                  "What the CSV follows, repeatable: particle:N, ball:N, particles (every knot), balls (every "
                  "ball: position, velocity, spin, orientation) or energy; units in the column names")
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
    if (!a->csv.empty() && a->csv != "-") check_output_file("--csv", a->csv);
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
      if (csv && !csv->to_stdout())
        std::cerr << "swish simulate: no trajectory written (" << a->csv << " left as it was)\n";
      throw;
    }
    progress.finish();
    if (csv) csv->commit();
    print_summary(csv && csv->to_stdout() ? std::cerr : std::cout, m, s, wall(), sim);
    return kExitOk;
  };
}

}  // namespace swish::cli
