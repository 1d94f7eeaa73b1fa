// swish snapshot SCENE --baseline DIR: render chosen frames and compare each
// with its stored baseline (or accepted alternatives), or update them.

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "io/frame_files.hpp"
#include "io/png_io.hpp"
#include "io/text_io.hpp"
#include "render/image_compare.hpp"
#include "render/renderer.hpp"
#include "render/scene_assets.hpp"
#include "scene/scene_loader.hpp"
#include "tools/frame_loop/frame_loop.hpp"
#include "tools/swish/commands.hpp"
#include "tools/swish/outputs.hpp"

namespace swish::cli {

namespace {

namespace fs = std::filesystem;

struct SnapshotArgs : SceneArgs, FrameArgs {
  std::string baseline, frames = "0", report;
  bool update = false;
  double channel = render::Tolerance{}.channel, fraction = render::Tolerance{}.fraction;
};

// DIR/frame_00015.png, then the accepted alternatives DIR/frame_00015_1.png, _2, ...
std::vector<std::string> baselines_of(const std::string& dir, int k) {
  std::vector<std::string> out;
  const std::string main = io::frame_path(dir, k);
  if (fs::exists(main)) out.push_back(main);
  const std::string stem = main.substr(0, main.size() - 4);
  for (int alt = 1; fs::exists(stem + "_" + std::to_string(alt) + ".png"); ++alt)
    out.push_back(stem + "_" + std::to_string(alt) + ".png");
  return out;
}

std::pair<std::string, std::string> read_renderer_file(const std::string& dir) {
  std::ifstream in(dir + "/renderer.txt");
  std::string line, renderer, version;
  while (std::getline(in, line)) {
    if (line.rfind("GL_RENDERER: ", 0) == 0) renderer = line.substr(13);
    if (line.rfind("GL_VERSION: ", 0) == 0) version = line.substr(12);
  }
  return {renderer, version};
}

std::string percent(double f) {
  std::ostringstream o;
  o << std::setprecision(3) << 100.0 * f << "%";
  return o.str();
}

// Frame k against its baseline and the accepted alternatives: prints the
// outcome, writes expected | actual | difference into `report` when none
// matches, and says whether one did.
bool check_frame(const SnapshotArgs& a, int k, const io::Image& img, const std::string& report,
                 const render::Tolerance& tol) {
  const std::string name = "frame " + std::to_string(k);
  const std::vector<std::string> candidates = baselines_of(a.baseline, k);
  if (candidates.empty()) {
    std::cout << name << ": FAIL no baseline " << io::frame_path(a.baseline, k) << " (run with --update to make it)\n";
    return false;
  }
  render::Comparison best;
  std::string best_path;
  io::Image best_image;
  for (const std::string& path : candidates) {
    io::Image expected = io::read_png(path);
    const render::Comparison c = render::compare(expected, img, tol);
    if (best_path.empty() || (c.same_size && (!best.same_size || c.fraction_beyond < best.fraction_beyond))) {
      best = c;
      best_path = path;
      best_image = std::move(expected);
    }
    if (c.pass) break;
  }
  const std::string against = fs::path(best_path).filename().string();
  if (best.pass) {
    std::cout << name << ": ok against " << against << " (" << percent(best.fraction_beyond) << " of pixels beyond "
              << tol.channel << ", max difference " << best.max_diff << ")\n";
    return true;
  }
  fs::create_directories(report);
  const std::string out = io::frame_path(report, k);
  io::write_png(out, render::side_by_side(best_image, img, tol));
  if (!best.same_size)
    std::cout << name << ": FAIL size " << img.width << "x" << img.height << " against " << against << "'s "
              << best_image.width << "x" << best_image.height << "; expected | actual | difference in " << out << "\n";
  else
    std::cout << name << ": FAIL " << percent(best.fraction_beyond) << " of pixels beyond " << tol.channel
              << " (at most " << percent(tol.fraction) << " allowed), max difference " << best.max_diff << " against "
              << against << "; expected | actual | difference in " << out << "\n";
  return false;
}

int run_snapshot(const SnapshotArgs& a) {
  a.apply();
  const Scene scene = load_scene_warned(a.scene, a.set);
  const auto [width, height] = parse_size(a.size);
  const std::vector<int> frames = parse_frame_list(
      a.frames, frame_count(scene.duration_s, a.fps, "simulation.duration_s"), "simulation.duration_s");
  check_run_size(scene, static_cast<double>(frames.back()) / a.fps, "");
  const char* env = std::getenv("SWISH_UPDATE_SNAPSHOTS");
  const bool update = a.update || (env && std::string(env) == "1");
  if (!update && !fs::is_directory(a.baseline))
    throw SceneError("--baseline " + a.baseline + ": no such folder (run with --update to make the baselines)");
  const std::string report = a.report.empty() ? a.baseline + ".report" : a.report;
  if (update)
    check_output_folder("--baseline", a.baseline);
  else
    check_output_folder("--report", report);
  check_frame_memory(width, height, a.samples, "--size " + a.size);
  auto ctx = render::make_gl_context(render::parse_gl_backend(a.gl));
  const GlLimitsSeen gl = check_gl_options(*ctx, width, height, a.samples);
  render::RenderAssets assets = render::load_scene_assets(scene, gl.max_texture);
  render::Renderer renderer(*ctx, assets, {width, height, a.samples, render::shadow_map_for(width, height)});
  const render::Tolerance tol{a.channel, a.fraction};

  const auto [made_renderer, made_version] = read_renderer_file(a.baseline);
  const std::string now_renderer = renderer.gl_renderer(), now_version = renderer.gl_version();
  if (!update && (!made_renderer.empty() || !made_version.empty()) &&
      (made_renderer != now_renderer || made_version != now_version))
    std::cout << "note: the baselines were made by " << made_renderer << ", " << made_version << "; this is "
              << now_renderer << ", " << now_version << "\n";

  int failed = 0;
  std::unique_ptr<OutputFolder> baseline;
  if (update) {
    baseline = std::make_unique<OutputFolder>("--baseline", a.baseline, true);
    baseline->keep();
  }
  frames::render_frames(scene, renderer, a.fps, frames, [&](int k, io::Image img) {
    const std::string name = "frame " + std::to_string(k);
    if (update) {
      io::write_png(io::frame_path(a.baseline, k), img);
      std::cout << name << ": baseline written\n";
      return;
    }
    if (!check_frame(a, k, img, report, tol)) ++failed;
  });
  if (update) {
    io::write_text_whole(a.baseline + "/renderer.txt",
                         "GL_RENDERER: " + now_renderer + "\nGL_VERSION: " + now_version + "\n");
    return kExitOk;
  }
  std::cout << (failed ? std::to_string(failed) + " of " : "all ") << frames.size() << " frames "
            << (failed ? "differ" : "match") << "\n";
  return failed ? kExitSnapshotsDiffer : kExitOk;
}

}  // namespace

Runner add_snapshot(CLI::App& app) {
  auto a = std::make_shared<SnapshotArgs>();
  CLI::App* cmd = app.add_subcommand("snapshot", "Compare rendered frames with stored baselines, or update them");
  add_scene_args(*cmd, *a);
  cmd->add_option("--baseline", a->baseline,
                  "Folder of baseline frames (frame_00015.png, alternatives frame_00015_1.png, ...)")
      ->required();
  cmd->add_option("--frames", a->frames, "Frames to check, e.g. 0,15,40:45")->default_val("0");
  add_frame_args(*cmd, *a, "320x180",
                 "Frame size WIDTHxHEIGHT, at most the GL's largest renderbuffer and viewport (llvmpipe: 16384) and "
                 "within the memory budget",
                 WithSamples::kNo);
  cmd->add_flag("--update", a->update, "Rewrite the baselines (also SWISH_UPDATE_SNAPSHOTS=1)");
  cmd->add_option("--report", a->report,
                  "Where failed frames' expected | actual | difference images go (default: BASELINE.report)");
  cmd->add_option("--tolerance", a->channel, "Per-channel tolerance, 0..1 of full scale")
      ->check(finite_number(0.0, 1.0))
      ->default_val(render::Tolerance{}.channel);
  cmd->add_option("--max-fraction", a->fraction, "Largest fraction of pixels allowed beyond the tolerance")
      ->check(finite_number(0.0, 1.0))
      ->default_val(render::Tolerance{}.fraction);
  return [a] { return run_snapshot(*a); };
}

}  // namespace swish::cli
