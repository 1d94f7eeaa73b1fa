// swish compare SCENE --vary key=v1,v2 ... -o OUT.mp4: the same scene under
// several settings, side by side in one labelled video, with what each cost.

#include <stdlib.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <memory>
#include <thread>
#include <utility>

#include "io/frame_files.hpp"
#include "io/process.hpp"
#include "io/text_io.hpp"
#include "io/video_format.hpp"
#include "scene/scene_loader.hpp"
#include "tools/compare/layout.hpp"
#include "tools/compare/plan.hpp"
#include "tools/compare/results.hpp"
#include "tools/compare/tables.hpp"
#include "tools/compare/tiling.hpp"
#include "tools/swish/commands.hpp"
#include "tools/swish/outputs.hpp"
#include "tools/swish/progress.hpp"
#include "tools/swish/report.hpp"
#include "tools/swish/stop_signals.hpp"

namespace swish::cli {

namespace {

namespace fs = std::filesystem;

struct CompareArgs : FrameArgs {
  std::string scene, out, gif, keep, memory_budget;
  std::vector<std::string> vary, set, assemble;
  std::string preset;
  double seconds = -1.0;
  int jobs = 0, threads = 0, crf = -1;
  bool plan = false, force = false, quiet = false, no_cost = false;
};

// The swish program itself, a full path, for the variants' commands.
std::string self_path() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot find the swish program's own path");
  return p.string();
}

// Where a --vary's value went wrong: "--set K=V: why" from the scene loader
// becomes "--vary K=V1,V2: the value V: why".
[[noreturn]] void rethrow_for_vary(const SceneError& e, const std::vector<compare::Vary>& varies,
                                   const std::vector<std::string>& specs) {
  const std::string what = e.what();
  for (std::size_t k = 0; k < varies.size(); ++k)
    for (const std::string& v : varies[k].values) {
      const std::string prefix = "--set " + varies[k].key + "=" + v + ": ";
      if (what.rfind(prefix, 0) != 0) continue;
      const std::string why = what.substr(prefix.size());
      // A wrong key is wrong for every value; a wrong value is named.
      const bool key_wrong =
          why.find("unknown key") != std::string::npos || why.find("not a table") != std::string::npos;
      throw SceneError("--vary " + specs[k] + ": " + (key_wrong ? "" : "the value " + v + ": ") + why);
    }
  throw e;
}

// Makes the folder a file of `option` goes into, as swish render -o does.
void make_parent(const std::string& option, const std::string& file, const io::VideoSettings& settings = {}) {
  if (file.empty()) return;
  if (fs::is_directory(file)) throw SceneError(option + " " + file + ": is a folder; expected a file name");
  const fs::path parent = fs::absolute(file).parent_path();
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (!fs::is_directory(parent)) throw SceneError(option + " " + file + ": cannot make the folder " + parent.string());
  if (option == "-o" && io::video_format_for(file) == nullptr)
    throw SceneError("-o " + file + ": swish writes " + io::video_extensions() +
                     " (the container and codec follow the extension)");
  if (option == "-o") {
    const std::string problem = io::video_settings_problem(*io::video_format_for(file), settings);
    if (!problem.empty()) throw SceneError(problem);
  }
  check_output_file(option, file, option == "--gif" ? std::vector<std::string>{".gif"} : std::vector<std::string>{});
}

// The summary tables beside the video: OUT.mp4 -> OUT.csv, OUT.md.
std::string beside(const std::string& out, const std::string& ext) {
  return (fs::path(out).parent_path() / fs::path(out).stem()).string() + ext;
}

// Assembles the variant folders into the video and the tables, and prints the table.
int assemble_and_report(std::vector<compare::Result> results, const CompareArgs& a) {
  const auto [rows, columns] = compare::layout(results);
  {
    std::unique_ptr<Progress> progress;
    compare::assemble(results, rows, columns, a.out, a.gif, !a.no_cost, {a.fps, a.crf, a.preset},
                      [&](int done, int total) {
                        if (a.quiet) return;
                        if (!progress) progress = std::make_unique<Progress>("assemble", total, "frames");
                        progress->update(done);
                      });
  }
  compare::write_tables(results, beside(a.out, ".csv"), beside(a.out, ".md"), !a.keep.empty());
  std::cout << compare::markdown_table(results);
  std::cout << "video       " << a.out << " (" << rows << " x " << columns << " tiles of " << results[0].run.width
            << " x " << results[0].run.height << ", H.264, " << results[0].run.fps << " fps)\n";
  if (!a.gif.empty()) std::cout << "gif         " << a.gif << "\n";
  std::cout << "tables      " << beside(a.out, ".csv") << ", " << beside(a.out, ".md") << "\n";
  return kExitOk;
}

// The variants' commands and where they write.
struct Plan {
  std::vector<std::string> names, dirs;
  std::vector<std::vector<std::string>> commands;
};

// Every variant loads (so that a bad --vary fails before any work); gives
// the simulated time, --seconds or the scene's.
double check_variants(const CompareArgs& a, const std::vector<compare::Vary>& varies,
                      const std::vector<compare::Variant>& variants) {
  double seconds = a.seconds;
  for (const compare::Variant& v : variants) {
    try {
      const Scene scene = load_scene_warned(a.scene, v.set);
      const double s = seconds < 0 ? scene.duration_s : seconds;
      check_run_size(scene, s, a.seconds >= 0 ? "--seconds " + num(a.seconds) : "");
      frame_count(s, a.fps, a.seconds >= 0 ? "--seconds " + num(a.seconds) : "simulation.duration_s");
      if (seconds < 0) seconds = scene.duration_s;
    } catch (const SceneError& e) {
      rethrow_for_vary(e, varies, a.vary);
    }
  }
  return seconds;
}

// Runs the plan here, `jobs` renders at once, each with its share of the
// cores, with one progress bar over all their frames. Gives 0, or 128 + the
// signal that stopped it (the running renders are stopped too); throws when
// a render fails other than by instability.
int run_plan(const Plan& plan, const CompareArgs& a, const std::string& root, int frames_each) {
  const int cores = std::max(1u, std::thread::hardware_concurrency());
  const int jobs = std::min<int>(a.jobs > 0 ? a.jobs : cores, static_cast<int>(plan.commands.size()));
  const int share = a.threads > 0 ? a.threads : std::max(1, cores / jobs);
  const std::size_t n = plan.commands.size();
  Progress progress("compare", static_cast<double>(frames_each) * static_cast<double>(n), "frames");
  struct Job {
    std::size_t index;
    pid_t pid;
    bool stopped = false;  // sent its SIGTERM (once: a second one ends a render at once)
  };
  std::vector<Job> running;
  std::vector<bool> done(n, false);
  std::size_t next = 0;
  std::string failure;
  auto log_of = [&](std::size_t k) { return root + "/" + plan.names[k] + ".log"; };
  // Until every variant ran, or one failed or a signal came and the running ones ended.
  while ((next < n && failure.empty() && caught_signal() == 0) || !running.empty()) {
    while (failure.empty() && caught_signal() == 0 && next < n && static_cast<int>(running.size()) < jobs) {
      std::vector<std::string> c = plan.commands[next];
      c.insert(c.begin() + 3, {"--threads", std::to_string(share)});
      running.push_back(
          {next, io::spawn(c, "/dev/null", log_of(next), {"LP_NUM_THREADS=" + std::to_string(share)}), false});
      ++next;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    if (caught_signal() != 0 || !failure.empty())
      for (Job& j : running)
        if (!std::exchange(j.stopped, true)) kill(j.pid, SIGTERM);
    for (auto it = running.begin(); it != running.end();) {
      const int code = io::poll_exit(it->pid);
      if (code < 0) {
        ++it;
        continue;
      }
      done[it->index] = true;
      if (code != 0 && code != kExitUnstable && failure.empty() && caught_signal() == 0)
        failure = "variant " + plan.names[it->index] + " failed (swish render exit " + std::to_string(code) +
                  "): " + io::read_text(log_of(it->index));
      it = running.erase(it);
    }
    double frames = 0;
    for (std::size_t k = 0; k < n; ++k)
      frames += done[k] ? frames_each : (k < next ? io::count_frame_files(plan.dirs[k]) : 0);
    if (!a.quiet) progress.update(frames);
  }
  progress.finish();
  if (caught_signal() != 0) {
    std::cerr << "swish compare: " << caught_what() << "; no video written"
              << (a.keep.empty() ? "" : ", the finished variants are in " + a.keep) << "\n";
    return 128 + caught_signal();
  }
  if (!failure.empty()) throw std::runtime_error(failure);
  for (std::size_t k = 0; k < n; ++k) fs::remove(log_of(k));
  return kExitOk;
}

// --assemble DIRS: tiles folders --plan's commands wrote.
int run_assemble(const CompareArgs& a) {
  if (!a.scene.empty() || !a.vary.empty()) throw SceneError("--assemble takes variant folders, not a SCENE or --vary");
  std::vector<compare::Result> results;
  for (const std::string& dir : a.assemble) results.push_back(compare::read_result(dir));
  make_parent("-o", a.out, {a.fps, a.crf, a.preset});
  make_parent("--gif", a.gif);
  return assemble_and_report(std::move(results), a);
}

// The --vary lists, each key once.
std::vector<compare::Vary> parse_varies(const CompareArgs& a) {
  std::vector<compare::Vary> varies;
  for (const std::string& spec : a.vary) varies.push_back(compare::parse_vary(spec));
  for (std::size_t i = 0; i < varies.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (varies[i].key == varies[j].key)
        throw SceneError("--vary " + a.vary[i] + ": " + varies[i].key + " varies twice");
  return varies;
}

// What every variant's render command shares.
compare::RenderSpec spec_of(const CompareArgs& a, double seconds) {
  compare::RenderSpec spec;
  spec.swish = self_path();
  spec.scene = fs::absolute(a.scene).string();
  spec.seconds = seconds;
  spec.fps = a.fps;
  spec.samples = a.samples;
  spec.size = a.size;
  spec.gl = a.gl;
  spec.memory_budget = a.memory_budget;
  return spec;
}

// --plan: the commands on stdout, and how to assemble after them.
int print_plan(const Plan& plan, const CompareArgs& a) {
  for (const auto& c : plan.commands) std::cout << compare::shell_line(c) << "\n";
  std::string assemble = "swish compare --assemble";
  for (const std::string& d : plan.dirs) assemble += " " + compare::shell_line({d});
  std::cerr << "swish compare: " << plan.commands.size()
            << " commands, one per variant; run them (e.g. parallel < plan.txt), then:\n  " << assemble << " -o "
            << compare::shell_line({a.out}) << "\n";
  return kExitOk;
}

int run_compare(const CompareArgs& a) {
  SceneArgs own;  // the memory budget, for the variants' checks here
  own.memory_budget = a.memory_budget;
  own.apply();
  // Everything that can be wrong with the input is found before any work.
  if (!a.gif.empty() && fs::path(a.gif).extension() != ".gif")
    throw SceneError("--gif " + a.gif + ": expected a file name ending in .gif");
  if (io::find_program("ffmpeg").empty() && !a.plan)
    throw SceneError("swish compare needs the ffmpeg program, which is not on PATH (apt-get install ffmpeg)");
  if (!a.assemble.empty()) return run_assemble(a);
  if (a.scene.empty()) throw SceneError("compare: a SCENE is needed (or --assemble DIRS...)");
  if (a.vary.empty()) throw SceneError("compare: give at least one --vary key.path=value1,value2,...");
  const std::vector<compare::Vary> varies = parse_varies(a);
  const std::vector<compare::Variant> variants = compare::variants(a.set, varies);
  const double seconds = check_variants(a, varies, variants);
  const auto [width, height] = parse_size(a.size);
  check_frame_memory(width, height, a.samples, "--size " + a.size);
  if (!a.plan) check_gl_options(*render::make_gl_context(render::parse_gl_backend(a.gl)), width, height, a.samples);
  if (a.plan && a.keep.empty())
    throw SceneError("--plan needs --keep-frames DIR: the folder the variants' commands write their frames to");

  const compare::RenderSpec spec = spec_of(a, seconds);

  // The variants' folders: --keep-frames, or a temporary one beside the video.
  std::string root;
  struct Cleanup {
    std::string dir;
    std::unique_ptr<io::RemovedOnDeath> guard;  // should compare be killed, kill -9 included
    ~Cleanup() {
      std::error_code ec;
      if (!dir.empty()) fs::remove_all(dir, ec);
    }
  } cleanup;
  if (!a.plan) {
    make_parent("-o", a.out, {a.fps, a.crf, a.preset});
    make_parent("--gif", a.gif);
  }
  std::unique_ptr<OutputFolder> keep;
  if (!a.keep.empty()) {
    keep = std::make_unique<OutputFolder>("--keep-frames", a.keep, a.force);
    keep->keep();
    root = fs::absolute(a.keep).string();
  } else {
    const fs::path parent = fs::absolute(a.out).parent_path();
    std::string t = (parent / ("." + fs::path(a.out).filename().string() + ".frames-XXXXXX")).string();
    if (!mkdtemp(t.data())) throw std::runtime_error("cannot make a temporary folder in " + parent.string());
    root = cleanup.dir = t;
    cleanup.guard = std::make_unique<io::RemovedOnDeath>(std::vector<std::string>{t});
  }
  Plan plan;
  for (const compare::Variant& v : variants) {
    plan.names.push_back(v.name);
    plan.dirs.push_back(root + "/" + v.name);
    plan.commands.push_back(compare::render_command(spec, v, plan.dirs.back()));
  }

  if (a.plan) return print_plan(plan, a);
  const int frames_each = frame_count(seconds, a.fps, "--seconds");
  if (const int code = run_plan(plan, a, root, frames_each); code != kExitOk) return code;
  std::vector<compare::Result> results;
  for (const std::string& dir : plan.dirs) results.push_back(compare::read_result(dir));
  return assemble_and_report(std::move(results), a);
}

}  // namespace

Runner add_compare(CLI::App& app) {
  auto a = std::make_shared<CompareArgs>();
  CLI::App* cmd = app.add_subcommand(
      "compare", "Render a scene under several settings and tile them into one labelled video, with what each cost");
  cmd->add_option("SCENE", a->scene, "Scene file (TOML); not with --assemble");
  cmd->add_option("--vary", a->vary,
                  "A scene value and the values it takes, e.g. --vary net.structural.damper_n_s_m=10,50,150. "
                  "Every combination is one variant; two --vary make a grid (rows for the first)")
      ->type_name("KEY.PATH=V1,V2,...")
      ->allow_extra_args(false);
  cmd->add_option("--set", a->set, "A scene value every variant shares, e.g. --set thrower.count=1")
      ->type_name("KEY.PATH=VALUE")
      ->allow_extra_args(false);
  cmd->add_option(
         "-o,--output", a->out,
         "The video; its extension picks the format as render's --video does (.mp4, .mkv, .webm, .mov, .gif); the "
         "tables go beside it as .csv and .md")
      ->required();
  add_seconds_arg(*cmd, a->seconds);
  add_frame_args(*cmd, *a, "640x360", "Each tile's size WIDTHxHEIGHT", WithSamples::kYes);
  cmd->add_option("--jobs", a->jobs, "Variants rendered at once (default: one per core)")->check(CLI::PositiveNumber);
  cmd->add_option("--threads", a->threads,
                  "Threads each variant's render may use (default: the cores shared among --jobs); results do not "
                  "depend on it")
      ->check(CLI::Range(0, 256));
  cmd->add_option("--memory-budget", a->memory_budget,
                  "Refuse a variant that would need more memory than this, e.g. 8G or 512M (default: a quarter of "
                  "the machine's memory, or SWISH_MEMORY_BUDGET); each variant's render gets it too")
      ->type_name("SIZE");
  add_video_quality_args(*cmd, a->crf, a->preset);
  cmd->add_option("--gif", a->gif, "Also write the comparison as a GIF (palettegen/paletteuse)");
  cmd->add_option("--keep-frames", a->keep, "Keep each variant's frames and summary.json in a folder of this one");
  cmd->add_flag("--plan", a->plan,
                "Write one swish render command per variant to stdout (for GNU parallel or a Slurm job array) "
                "instead of running them; needs --keep-frames");
  cmd->add_option("--assemble", a->assemble,
                  "Tile these variant folders (as --plan's commands wrote them) into the video, instead of rendering")
      ->type_name("DIR ...")
      ->expected(1, -1);
  cmd->add_flag("--no-cost", a->no_cost,
                "Leave each tile's measured cost (simulation ms per simulated s) off, so that the video is the same "
                "bit for bit from run to run (the tables still have it)");
  cmd->add_flag("--force", a->force, "Write into a --keep-frames folder that is not empty");
  cmd->add_flag("-q,--quiet", a->quiet, "No progress bar");
  cmd->footer(
      "A variant the stability monitor stops keeps its last good frame, marked UNSTABLE; the others play on, and "
      "swish compare still exits 0.");
  return [a] { return run_compare(*a); };
}

}  // namespace swish::cli
