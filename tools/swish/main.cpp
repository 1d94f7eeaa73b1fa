// swish: an off-screen animation generator for mass-spring nets and balls.

#include <algorithm>
#include <cctype>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <map>
#include <set>
#include <sstream>

#include "engine/limits.hpp"
#include "engine/monitor.hpp"
#include "engine/parallel.hpp"
#include "render/gl_api.hpp"
#include "scene/nearest.hpp"
#include "tools/swish/commands.hpp"
#include "tools/swish/man_page.hpp"
#include "tools/swish/stop_signals.hpp"

namespace swish::cli {

void add_scene_args(CLI::App& cmd, SceneArgs& args) {
  cmd.add_option("SCENE", args.scene, "Scene file (TOML), e.g. scenes/basket.toml")->required();
  cmd.add_option("--set", args.set, "Override a scene value, e.g. --set net.structural.damper_n_s_m=150")
      ->type_name("KEY.PATH=VALUE")
      ->allow_extra_args(false);
  cmd.add_option("--threads", args.threads,
                 "Threads the engine may use (default: one per core); results do not depend on it")
      ->check(CLI::Range(0, 256));
  cmd.add_option("--memory-budget", args.memory_budget,
                 "Refuse a scene or an option that would need more memory than this, e.g. 8G or 512M "
                 "(default: a quarter of the machine's memory, or SWISH_MEMORY_BUDGET)")
      ->type_name("SIZE");
}

void add_frame_args(CLI::App& cmd, FrameArgs& args, const std::string& default_size, const std::string& size_help,
                    WithSamples samples) {
  args.size = default_size;
  cmd.add_option("--fps", args.fps, "Frames per simulated second")->check(CLI::Range(1, 1000))->default_val(30);
  cmd.add_option("--size", args.size, size_help)->default_val(default_size);
  if (samples == WithSamples::kYes)
    cmd.add_option("--samples", args.samples,
                   "MSAA samples (1: none), at most what the GL gives (GL_MAX_SAMPLES; llvmpipe: 4)")
        ->check(CLI::Range(1, 16))
        ->default_val(4);
  cmd.add_option("--gl", args.gl,
                 "OpenGL backend: auto (OSMesa where it is installed, else EGL surfaceless), osmesa or egl; the same "
                 "pixels on one Mesa")
      ->check(CLI::IsMember({"auto", "osmesa", "egl"}))
      ->default_val("auto");
}

void add_seconds_arg(CLI::App& cmd, double& seconds) {
  cmd.add_option("--seconds", seconds, "Simulated time, s (default: the scene's simulation.duration_s)")
      ->check(finite_number(0.0, 1e9));
}

static std::uint64_t parse_memory_size(const std::string& what, const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  std::string unit(end ? end : "");
  if (!unit.empty() && (unit.back() == 'B' || unit.back() == 'b')) unit.pop_back();
  if (unit.size() == 2 && (unit[1] == 'i' || unit[1] == 'I')) unit.pop_back();
  const std::string units = "KMGT";
  double scale = 1.0;
  if (unit.size() == 1 && units.find(static_cast<char>(std::toupper(unit[0]))) != std::string::npos)
    scale = std::pow(1024.0, 1.0 + static_cast<double>(units.find(static_cast<char>(std::toupper(unit[0])))));
  else if (!unit.empty())
    throw SceneError(what + " " + text + ": expected a size such as 8G, 512M or 1000000 (bytes)");
  const double bytes = v * scale;
  if (text.empty() || end == text.c_str() || !std::isfinite(bytes) || bytes < 1e6 || bytes > 1e18)
    throw SceneError(what + " " + text + ": expected a size from 1M to 1E bytes, such as 8G or 512M");
  return static_cast<std::uint64_t>(bytes);
}

CLI::Validator finite_number(double lo, double hi) {
  auto fmt = [](double v) {
    std::ostringstream o;
    o << v;
    return o.str();
  };
  const std::string range = "from " + fmt(lo) + " to " + fmt(hi);
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (text.empty() || end != text.c_str() + text.size())
          return "expected a number " + range + ", got \"" + text + "\"";
        if (!std::isfinite(v) || v < lo || v > hi) return "must be a finite number " + range + ", got " + text;
        return "";
      },
      "NUMBER " + range);
}

void check_run_size(const Scene& scene, double seconds, const std::string& option) {
  const double work = swish::run_work(scene.model, seconds);
  if (work <= swish::kMaxWork) return;
  const auto dt = scene.located.find("simulation.dt_s");
  const std::string blame = !option.empty()             ? option + ": "
                            : dt != scene.located.end() ? dt->second + "simulation.dt_s: "
                                                        : scene.path + ": simulation.dt_s: ";
  std::ostringstream o;
  o << blame << swish::describe_run(scene.model, seconds) << " is about " << std::setprecision(2) << work
    << " element-evaluations, beyond what a run can finish (" << swish::kMaxWork << ", about "
    << swish::kMaxWork / swish::kWorkPerSecond / 3600.0 << " hours at the basket's pace); "
    << "use a larger simulation.dt_s or a shorter run";
  throw SceneError(o.str());
}

int frame_count(double seconds, int fps, const std::string& option) {
  const double frames = std::floor(seconds * fps + 1e-9) + 1.0;
  if (frames > static_cast<double>(kMaxFrames)) {
    std::ostringstream o;
    o << option << ": " << std::setprecision(3) << seconds << " s at " << fps << " fps is " << frames
      << " frames; a run has at most " << kMaxFrames;
    throw SceneError(o.str());
  }
  return static_cast<int>(frames);
}

void check_frame_memory(int width, int height, int samples, const std::string& option) {
  // The multisampled colour and depth (8 bytes a sample), the resolved and
  // cached frames, the frames queued for and inside the PNG encoders (RGBA
  // and their filtered rows): measured near 125 bytes a pixel at 4 samples.
  const double pixels = static_cast<double>(width) * height;
  const double need = pixels * (16.0 * samples + 60.0);
  const double budget = static_cast<double>(swish::memory_budget_bytes());
  if (need > budget)
    throw SceneError(option + ": frames of " + std::to_string(width) + " x " + std::to_string(height) + " with " +
                     std::to_string(samples) + " samples need about " + swish::bytes_text(need) +
                     ", beyond the memory budget of " + swish::bytes_text(budget) +
                     " (set with --memory-budget or SWISH_MEMORY_BUDGET)");
}

GlLimitsSeen check_gl_options(const render::GlContext& ctx, int width, int height, int samples) {
  const render::GlLimits l = render::gl_limits(ctx);
  const GlLimitsSeen seen{l.max_samples, l.max_frame_side(), l.max_texture};
  if (samples > seen.max_samples)
    throw SceneError("--samples " + std::to_string(samples) + ": this OpenGL gives at most " +
                     std::to_string(seen.max_samples) + " samples (GL_MAX_SAMPLES)");
  if (width > seen.max_side || height > seen.max_side)
    throw SceneError("--size " + std::to_string(width) + "x" + std::to_string(height) +
                     ": this OpenGL draws frames of at most " + std::to_string(seen.max_side) +
                     " pixels a side (its largest renderbuffer and viewport)");
  return seen;
}

std::pair<int, int> parse_size(const std::string& s) {
  const auto x = s.find('x');
  try {
    std::size_t a = 0, b = 0;
    const int w = std::stoi(s.substr(0, x), &a), h = std::stoi(s.substr(x + 1), &b);
    if (x != std::string::npos && a == x && b == s.size() - x - 1 && w >= 2 && h >= 2 && w <= 16384 && h <= 16384)
      return {w, h};
  } catch (const std::exception&) {
  }
  throw SceneError("--size " + s + ": expected WIDTHxHEIGHT, e.g. 1280x720");
}

// "0,15,40:45" -> {0, 15, 40, 41, ..., 45}, sorted, unique, each below
// `total` (the run's frame count).
std::vector<int> parse_frame_list(const std::string& s, int total, const std::string& source) {
  std::vector<int> out;
  std::stringstream in(s);
  std::string part;
  auto bad = [&] { return SceneError("--frames " + s + ": expected frame numbers and ranges, e.g. 0,15,40:45"); };
  auto past = [&](int k) {
    return SceneError("--frames " + s + ": frame " + std::to_string(k) + " is past the run, which has frames 0:" +
                      std::to_string(total - 1) + " (" + source + " at --fps)");
  };
  while (std::getline(in, part, ',')) {
    const auto colon = part.find(':');
    try {
      std::size_t used = 0;
      if (colon == std::string::npos) {
        const int k = std::stoi(part, &used);
        if (used != part.size() || k < 0) throw bad();
        if (k >= total) throw past(k);
        out.push_back(k);
      } else {
        std::size_t u2 = 0;
        const int a = std::stoi(part.substr(0, colon), &used), b = std::stoi(part.substr(colon + 1), &u2);
        if (used != colon || u2 != part.size() - colon - 1 || a < 0 || b < a) throw bad();
        if (b >= total) throw past(b);
        for (int k = a; k <= b; ++k) out.push_back(k);
      }
    } catch (const std::logic_error&) {
      throw bad();
    }
  }
  if (out.empty()) throw bad();
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

Scene load_scene_warned(const std::string& path, const std::vector<std::string>& set) {
  Scene scene = load_scene(path, set);
  static std::set<std::string> told;
  for (const std::string& w : scene.warnings)
    if (told.insert(w).second) std::cerr << "swish: warning: " << w << "\n";
  return scene;
}

void SceneArgs::apply() const {
  if (threads > 0) swish::set_thread_count(threads);
  if (!memory_budget.empty())
    swish::set_memory_budget_bytes(parse_memory_size("--memory-budget", memory_budget));
  else if (const char* env = std::getenv("SWISH_MEMORY_BUDGET"); env && *env)
    swish::set_memory_budget_bytes(parse_memory_size("SWISH_MEMORY_BUDGET", env));
}

namespace {

// CLI11's complaint as one line, with the nearest option of the subcommand
// when it names one it does not know.
std::string parse_error_line(const CLI::App& app, const CLI::ParseError& e) {
  std::string msg = e.what();
  for (char& c : msg)
    if (c == '\n') c = ' ';
  const CLI::App* sub = nullptr;
  for (const CLI::App* s : app.get_subcommands()) sub = s;
  if (sub && dynamic_cast<const CLI::ExtrasError*>(&e)) {
    std::vector<std::string> names;
    for (const CLI::Option* o : sub->get_options())
      for (const std::string& n : o->get_lnames()) names.push_back("--" + n);
    for (const std::string& arg : sub->remaining()) {
      const std::string word = arg.substr(0, arg.find('='));
      if (word.rfind("--", 0) != 0) continue;
      if (const std::string near = nearest(word, names); !near.empty()) {
        msg = "unknown option " + word + "; did you mean " + near + "?";
        break;
      }
    }
  }
  const std::string cmd = sub ? "swish " + sub->get_name() : std::string("swish");
  return cmd + ": " + msg + " (see " + cmd + " --help)";
}

// One rule for an option given twice (wrapper scripts add their own): the
// repeatable ones (--set, --vary, --trace, --assemble) collect every value,
// any other takes the last. And every --help ends with the exit statuses (a
// subcommand starts with the app's footer; one that sets its own gets them
// after it).
void apply_common_rules(CLI::App& app) {
  for (CLI::App* sub : app.get_subcommands({})) {
    for (CLI::Option* o : sub->get_options())
      if (o->get_items_expected_max() <= 1) o->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
    if (const std::string own = sub->get_footer(); own.find(app.get_footer()) == std::string::npos)
      sub->footer(own + "\n\n" + app.get_footer());
  }
}

}  // namespace

}  // namespace swish::cli

int main(int argc, char** argv) {
  using namespace swish::cli;
  CLI::App app{"swish: simulate mass-spring nets catching balls, headless"};
  app.name("swish");
  app.require_subcommand(1);
  app.set_version_flag("--version", "swish " SWISH_VERSION);
  app.footer(
      "Exit status: 0 ok, 1 stopped by the stability monitor, 2 bad input (nothing written), 3 other failure, "
      "4 snapshots differ, 130 interrupted, 143 terminated. An option given twice takes the last value, but for "
      "the repeatable ones (--set, --vary, --trace), which take every value.");
  std::map<CLI::App*, Runner> runners;
  auto add = [&](Runner (*f)(CLI::App&)) {
    Runner r = f(app);
    runners[app.get_subcommands({}).back()] = std::move(r);
  };
  add(add_check);
  add(add_simulate);
  add(add_render);
  add(add_snapshot);
  add(add_accuracy);
  add(add_compare);
  add(add_keys);
  add(add_new);
  apply_common_rules(app);
  // The manual page, from these definitions (the build writes swish.1 with it).
  if (argc == 2 && std::string(argv[1]) == "--man") {
    std::cout << man_page(app, "swish " SWISH_VERSION);
    return kExitOk;
  }
  // An unknown subcommand is named, with the nearest known one.
  std::vector<std::string> names;
  for (const CLI::App* s : app.get_subcommands({})) names.push_back(s->get_name());
  if (argc > 1 && argv[1][0] != '-' && std::find(names.begin(), names.end(), argv[1]) == names.end()) {
    const std::string near = swish::nearest(argv[1], names);
    std::cerr << "swish: unknown subcommand \"" << argv[1] << "\""
              << (near.empty() ? "" : "; did you mean \"" + near + "\"?") << " (see swish --help)\n";
    return kExitBadInput;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << parse_error_line(app, e) << "\n";
    return kExitBadInput;
  }
  // A file-size limit makes a write fail (EFBIG) instead of killing the
  // process, so that the half-written file is removed like any other.
  std::signal(SIGXFSZ, SIG_IGN);
  const StopSignals stop;
  for (auto& [cmd, run] : runners) {
    if (!cmd->parsed()) continue;
    try {
      return run();
    } catch (const swish::SceneError& e) {
      // Every mistake found, one line each (the loader's last line says
      // how many, as a compiler's does).
      for (const std::string& m : e.messages()) std::cerr << "swish: " << m << "\n";
      return kExitBadInput;
    } catch (const swish::StopRequested&) {
      std::cerr << "swish: " << caught_what() << "\n";
      return 128 + caught_signal();
    } catch (const swish::InstabilityError& e) {
      std::cerr << "swish: " << e.what() << "\n";
      return kExitUnstable;
    } catch (const std::exception& e) {
      std::cerr << "swish: " << e.what() << "\n";
      return kExitFailure;
    }
  }
  return kExitBadInput;
}
