// swish snapshot SCENE --baseline DIR: render chosen frames and compare each
// with its stored baseline (or accepted alternatives), saying whether the
// picture or the physics changed; or make and update baselines. The
// baseline folder's files, the manifest, the verdicts, the report images
// and the JUnit XML are tools/snapshot's.

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>

#include "io/frame_files.hpp"
#include "io/png_io.hpp"
#include "io/text_io.hpp"
#include "render/image_compare.hpp"
#include "render/renderer.hpp"
#include "render/scene_assets.hpp"
#include "render/view.hpp"
#include "scene/camera_fit.hpp"
#include "scene/scene_loader.hpp"
#include "tools/frame_loop/frame_loop.hpp"
#include "tools/snapshot/baseline_folder.hpp"
#include "tools/snapshot/junit.hpp"
#include "tools/snapshot/manifest.hpp"
#include "tools/snapshot/report_image.hpp"
#include "tools/snapshot/state_copy.hpp"
#include "tools/snapshot/verdict.hpp"
#include "tools/swish/commands.hpp"
#include "tools/swish/outputs.hpp"
#include "tools/swish/progress.hpp"
#include "tools/swish/stop_signals.hpp"

namespace swish::cli {

namespace {

namespace fs = std::filesystem;
using snapshot::Manifest;

struct SnapshotArgs : SceneArgs, FrameArgs {
  std::string baseline, frames = "0", report, junit, metric = "pixels";
  std::vector<std::string> masks;
  bool update = false, add_alternative = false, keep_actual = false;
  double channel = render::Tolerance{}.channel, fraction = render::Tolerance{}.fraction;
  double min_ssim = render::kDefaultMinSsim, physics_tolerance = -1.0;
  bool size_given = false, fps_given = false, frames_given = false;
};

// What a run checks against and asks for, settled before any work.
struct Plan {
  Scene scene;
  int width = 0, height = 0, fps = 0;
  std::vector<int> frames;
  bool update = false;
  std::optional<Manifest> existing;  // the baseline's manifest
  std::string report;
  std::vector<std::string> notes;  // said first: the scene differs from the baseline's, ...
  // What a picture that changed with the simulation identical is blamed on.
  std::string cause = "the renderer changed";
  std::string mismatch;  // the size or fps differ: every frame fails with this
  std::vector<render::Rect> masks;
};

std::string joined(const std::vector<std::string>& v) {
  std::string out;
  for (const std::string& s : v) out += (out.empty() ? "" : " ") + s;
  return out.empty() ? "(none)" : out;
}

// --mask X,Y,W,H (or none), checked against the frame.
std::vector<render::Rect> parse_masks(const std::vector<std::string>& texts, int width, int height) {
  std::vector<render::Rect> out;
  for (const std::string& t : texts) {
    if (t == "none") continue;
    render::Rect r;
    char c1 = 0, c2 = 0, c3 = 0;
    std::istringstream in(t);
    if (!(in >> r.x >> c1 >> r.y >> c2 >> r.width >> c3 >> r.height) || c1 != ',' || c2 != ',' || c3 != ',' ||
        !in.eof())
      throw SceneError("--mask " + t + ": expected X,Y,WIDTH,HEIGHT in pixels, e.g. 0,0,80,20, or none");
    if (r.x < 0 || r.y < 0 || r.width <= 0 || r.height <= 0 || r.x + r.width > width || r.y + r.height > height)
      throw SceneError("--mask " + t + ": not inside the " + std::to_string(width) + "x" + std::to_string(height) +
                       " frame");
    out.push_back(r);
  }
  return out;
}

std::optional<Manifest> existing_manifest(const std::string& dir) {
  if (!fs::is_directory(dir)) return std::nullopt;
  try {
    return snapshot::read_manifest(dir);
  } catch (const std::runtime_error& e) {
    throw SceneError(e.what());
  }
}

// Size and fps: given, else the baseline's, else the defaults. A given one
// that is not the baseline's is a mismatch (checking) or refused (adding
// an alternative).
void settle_frame(const SnapshotArgs& a, Plan& p) {
  const std::optional<Manifest>& m = p.existing;
  std::tie(p.width, p.height) = parse_size(a.size);
  p.fps = a.fps;
  if (m && !a.size_given) std::tie(p.width, p.height) = std::pair{m->width, m->height};
  if (m && !a.fps_given) p.fps = m->fps;
  if (!m || (p.update && !a.add_alternative)) return;
  std::string differs;
  if (m->width != p.width || m->height != p.height)
    differs = "size " + std::to_string(p.width) + "x" + std::to_string(p.height) + " (the baseline's is " +
              std::to_string(m->width) + "x" + std::to_string(m->height) + ")";
  if (m->fps != p.fps)
    differs += (differs.empty() ? "" : ", ") + std::to_string(p.fps) + " fps (the baseline's is " +
               std::to_string(m->fps) + ")";
  if (differs.empty()) return;
  if (a.add_alternative)
    throw SceneError("--add-alternative: this run's " + differs + ": an alternative is of its baseline's size and fps");
  p.mismatch = "this run asks for " + differs + ": give the baseline's or leave --size and --fps out, or --update";
}

// The scene's asset files as the manifest names them: from the baseline
// folder, or swish's own by their name in its assets/ folder.
std::vector<snapshot::AssetEntry> asset_entries(const SnapshotArgs& a, const Scene& scene) {
  std::vector<snapshot::AssetEntry> out;
  for (const auto& [role, ref] : scene.assets.all()) {
    const std::string file =
        ref->key.empty() ? "swish:assets/" + fs::path(ref->path).filename().string()
                         : fs::proximate(fs::absolute(ref->path), fs::absolute(a.baseline)).lexically_normal().string();
    out.push_back({role, file, snapshot::file_hash(ref->path)});
  }
  return out;
}

void note_scene_differences(const SnapshotArgs& a, Plan& p) {
  if (!p.existing || p.update) return;
  const Manifest& m = *p.existing;
  const std::string hash = snapshot::file_hash(a.scene);
  if (hash != m.scene_hash)
    p.notes.push_back("the scene file differs from the baseline's: " + a.scene + " hashes to " + hash + ", " +
                      m.scene_file + " did to " + m.scene_hash + " when the baseline was made");
  if (a.set != m.set)
    p.notes.push_back("--set differs from the baseline's: " + joined(a.set) + " against " + joined(m.set));
  if (!p.notes.empty()) p.cause = "the picture changed (the scene's camera or looks, or the renderer)";
  // Each asset the baseline recorded against the file drawn with now.
  std::string changed;
  for (const snapshot::AssetEntry& now : asset_entries(a, p.scene))
    for (const snapshot::AssetEntry& then : m.assets) {
      if (then.role != now.role || then.hash == now.hash) continue;
      p.notes.push_back("the " + now.role + " asset differs from the baseline's: " + now.file + " hashes to " +
                        now.hash + ", " + then.file + " did to " + then.hash + " when the baseline was made");
      changed += (changed.empty() ? "" : ", ") + now.role + " (" + now.file + ")";
    }
  if (!changed.empty() && hash == m.scene_hash && a.set == m.set)
    p.cause = "an asset changed: " + changed;
  else if (!changed.empty())
    p.cause = "the picture changed (the scene, its assets " + changed + ", or the renderer)";
}

Plan plan_run(const SnapshotArgs& a) {
  Plan p;
  p.scene = load_scene_warned(a.scene, a.set);
  p.update = a.update;
  if (!p.update && !fs::is_directory(a.baseline))
    throw SceneError("--baseline " + a.baseline + ": no such folder (run with --update to make the baselines)");
  p.existing = existing_manifest(a.baseline);
  if (a.add_alternative && !p.existing)
    throw SceneError("--add-alternative: " + a.baseline + " has no " + snapshot::kManifestName +
                     " (make the baseline with --update first)");
  settle_frame(a, p);
  const int total = frame_count(p.scene.duration_s, p.fps, "simulation.duration_s");
  if (!a.frames_given && p.existing && !p.existing->frames.empty()) {
    // The baseline's frames, which a shortened scene may no longer reach.
    for (const snapshot::FrameEntry& f : p.existing->frames) {
      if (f.frame >= total)
        throw SceneError(a.baseline + "/" + snapshot::kManifestName + ": frame " + std::to_string(f.frame) +
                         " is past the run, which has frames 0:" + std::to_string(total - 1) +
                         " (simulation.duration_s at " + std::to_string(p.fps) + " fps): give --frames, or --update");
      p.frames.push_back(f.frame);
    }
  } else {
    p.frames = parse_frame_list(a.frames, total, "simulation.duration_s");
  }
  check_run_size(p.scene, static_cast<double>(p.frames.back()) / p.fps, "");
  if (!a.masks.empty())
    p.masks = parse_masks(a.masks, p.width, p.height);
  else if (p.existing)
    p.masks = p.existing->masks;
  for (const render::Rect& r : p.masks)
    if (r.x + r.width > p.width || r.y + r.height > p.height)
      throw SceneError(a.baseline + "/" + snapshot::kManifestName + ": a mask (" + std::to_string(r.x) + "," +
                       std::to_string(r.y) + "," + std::to_string(r.width) + "," + std::to_string(r.height) +
                       ") is not inside the " + std::to_string(p.width) + "x" + std::to_string(p.height) +
                       " frame (--update --mask none drops the masks)");
  note_scene_differences(a, p);
  p.report = a.report.empty() ? a.baseline + ".report" : a.report;
  return p;
}

render::Tolerance tolerance_of(const SnapshotArgs& a) {
  render::Tolerance t;
  t.metric = render::parse_metric(a.metric);
  t.channel = a.channel;
  t.fraction = a.fraction;
  t.min_ssim = a.min_ssim;
  return t;
}

std::string suite_name(const SnapshotArgs& a) {
  fs::path dir = fs::absolute(a.baseline).lexically_normal();
  if (dir.filename().empty()) dir = dir.parent_path();  // "snapshots/basket/"
  return "swish snapshot " + dir.filename().string();
}

// The run's end, shared by every outcome: the JUnit file, the report's
// summary, the verdict's line and the exit code.
int conclude(const SnapshotArgs& a, const Plan& p, const std::vector<snapshot::CaseResult>& cases,
             const std::vector<std::string>& lines, double seconds) {
  const auto failed = std::count_if(cases.begin(), cases.end(), [](const auto& c) { return !c.passed; });
  if (!a.junit.empty()) io::write_text_whole(a.junit, snapshot::junit_xml(suite_name(a), cases, seconds));
  const std::string verdict = (failed ? std::to_string(failed) + " of " : "all ") + std::to_string(cases.size()) +
                              " frames " + (failed ? "differ" : "match");
  std::cout << verdict << "\n";
  if (failed || a.keep_actual) {
    std::string text;
    for (const std::string& l : lines) text += l + "\n";
    io::write_text_whole(p.report + "/summary.txt", text + verdict + "\n");
    std::cout << "report: " << p.report << "\n";
  } else {
    snapshot::remove_report_folder(p.report);
  }
  return failed ? kExitSnapshotsDiffer : kExitOk;
}

// The size or fps differ from the baseline's: every frame fails as that,
// nothing is drawn.
int run_mismatch(const SnapshotArgs& a, const Plan& p) {
  std::vector<snapshot::CaseResult> cases;
  std::vector<std::string> lines = p.notes;
  for (const std::string& n : p.notes) std::cout << "note: " << n << "\n";
  for (int k : p.frames) {
    const std::string line = "frame " + std::to_string(k) + ": FAIL " + p.mismatch;
    std::cout << line << "\n";
    lines.push_back(line);
    cases.push_back({"frame " + std::to_string(k), false, p.mismatch, "", 0.0});
  }
  return conclude(a, p, cases, lines, 0.0);
}

Manifest manifest_of(const SnapshotArgs& a, const Plan& p, const render::Renderer& renderer) {
  Manifest m;
  m.swish_version = SWISH_VERSION;
  // Relative to the baseline folder, so that a baseline committed with its scene names it anywhere.
  m.scene_file = fs::proximate(fs::absolute(a.scene), fs::absolute(a.baseline)).lexically_normal().string();
  m.scene_hash = snapshot::file_hash(a.scene);
  m.set = a.set;
  m.assets = asset_entries(a, p.scene);
  m.width = p.width;
  m.height = p.height;
  m.fps = p.fps;
  m.samples = a.samples;
  m.gl_renderer = renderer.gl_renderer();
  m.gl_version = renderer.gl_version();
  m.masks = p.masks;
  return m;
}

// Each frame's state as it is simulated, until its image is handed on.
struct States {
  std::map<int, std::pair<snapshot::StateCopy, std::uint64_t>> of;
  void keep(int k, const State& s) { of[k] = {snapshot::copy_of(s), state_hash(s)}; }
  std::pair<snapshot::StateCopy, std::uint64_t> take(int k) {
    auto node = of.extract(k);
    return std::move(node.mapped());
  }
};

int stopped() {
  std::cerr << "swish snapshot: " << caught_what() << "; nothing changed in the baseline\n";
  return 128 + caught_signal();
}

int run_update(const SnapshotArgs& a, const Plan& p, render::Renderer& renderer) {
  using Mode = snapshot::BaselineUpdate::Mode;
  OutputFolder folder("--baseline", a.baseline, true);
  folder.keep();
  Manifest next = a.add_alternative ? *p.existing : manifest_of(a, p, renderer);
  if (a.add_alternative) {
    next.gl_renderer = renderer.gl_renderer();
    next.gl_version = renderer.gl_version();
  }
  snapshot::BaselineUpdate update(a.baseline, next, a.add_alternative ? Mode::kAddAlternative : Mode::kReplace);
  const render::Tolerance tol = tolerance_of(a);
  States states;
  std::vector<std::string> said;
  Progress progress("snapshot --update", static_cast<double>(p.frames.size()), "frames");
  frames::render_frames(
      p.scene, renderer, p.fps, p.frames,
      [&](int k, io::Image img) {
        auto [state, hash] = states.take(k);
        std::string matches;
        for (const std::string& file :
             a.add_alternative ? snapshot::image_files(a.baseline, k) : std::vector<std::string>{})
          if (render::compare(io::read_png(a.baseline + "/" + file), img, tol, p.masks).pass && matches.empty())
            matches = file;
        said.push_back("frame " + std::to_string(k) + ": " + update.add(k, img, state, hash, matches));
        progress.update(static_cast<double>(said.size()));
      },
      [] { return caught_signal() == 0; }, nullptr, [&](int k, const State& s) { states.keep(k, s); });
  progress.finish();
  if (caught_signal() != 0) return stopped();
  for (const std::string& s : said) std::cout << s << "\n";
  for (const std::string& name : update.commit()) std::cout << "removed " << name << " (not made by this update)\n";
  const auto added = std::count_if(said.begin(), said.end(), [](const std::string& s) {
    return s.find(": alternative ") != std::string::npos || s.find(": baseline written") != std::string::npos;
  });
  std::cout << "baseline " << a.baseline << ": " << added << " of " << p.frames.size() << " frames written (" << p.width
            << "x" << p.height << " at " << p.fps << " fps, " << renderer.gl_renderer() << ")\n";
  if (!a.junit.empty()) {
    std::vector<snapshot::CaseResult> cases;
    for (int k : p.frames) cases.push_back({"frame " + std::to_string(k), true, "baseline updated", "", 0.0});
    io::write_text_whole(a.junit, snapshot::junit_xml(suite_name(a), cases, 0.0));
  }
  return kExitOk;
}

std::vector<snapshot::Candidate> candidates_of(const std::string& dir, int k) {
  std::vector<snapshot::Candidate> out;
  for (const std::string& file : snapshot::image_files(dir, k)) out.push_back({file, io::read_png(dir + "/" + file)});
  return out;
}

std::optional<snapshot::BaselineState> baseline_state(const SnapshotArgs& a, const Plan& p, int k) {
  if (!p.existing) return std::nullopt;
  const snapshot::FrameEntry* f = p.existing->frame(k);
  if (!f) return std::nullopt;
  snapshot::BaselineState b{f->state_hash, std::nullopt};
  try {
    b.copy = snapshot::read_state_copy(a.baseline + "/" + f->state_file);
  } catch (const std::runtime_error& e) {
    std::cerr << "swish snapshot: " << e.what() << "\n";
  }
  return b;
}

// The failed frame's report image, captioned.
void write_report_image(const Plan& p, int k, const io::Image& actual, const std::vector<snapshot::Candidate>& cands,
                        const snapshot::Verdict& v, const snapshot::Judge& judge) {
  const io::Image* expected = nullptr;
  for (const snapshot::Candidate& c : cands)
    if (c.file == v.against) expected = &c.image;
  const io::Image none;
  const std::string accepted =
      cands.size() > 1 ? " (closest of " + std::to_string(cands.size()) + " accepted)" : std::string();
  io::write_png(io::frame_path(p.report, k),
                snapshot::report_image(
                    expected ? *expected : none, actual, p.masks,
                    {"expected: " + v.against + accepted,
                     "actual, frame " + std::to_string(k) + ": " + v.physics_text.substr(0, v.physics_text.find(':')),
                     "difference (log scale): " + judge.short_figures(v.pixels)}));
}

int run_check(const SnapshotArgs& a, const Plan& p, render::Renderer& renderer) {
  const ViewSpec view = framed_view(p.scene.view, renderer.aspect());
  snapshot::Judge judge(
      tolerance_of(a), p.masks, a.physics_tolerance,
      [&](const snapshot::StateCopy& c) {
        return renderer.draw(render::make_draw_list(p.scene.model, snapshot::drawable_state(c), view));
      },
      p.cause);
  std::vector<std::string> lines;
  for (const std::string& n : p.notes) {
    std::cout << "note: " << n << "\n";
    lines.push_back("note: " + n);
  }
  std::vector<snapshot::CaseResult> cases;
  States states;
  Progress progress("snapshot", static_cast<double>(p.frames.size()), "frames");
  const auto start = std::chrono::steady_clock::now();
  auto last = start;
  frames::render_frames(
      p.scene, renderer, p.fps, p.frames,
      [&](int k, io::Image img) {
        auto [state, hash] = states.take(k);
        const std::vector<snapshot::Candidate> cands = candidates_of(a.baseline, k);
        snapshot::Verdict v = judge.judge(k, img, state, hash, cands, baseline_state(a, p, k));
        if (cands.empty())
          v.line = "FAIL no baseline " + io::frame_path(a.baseline, k) + " (run with --update to make it)";
        if (!v.pass && !cands.empty()) write_report_image(p, k, img, cands, v, judge);
        if (a.keep_actual) {
          fs::create_directories(p.report + "/actual");
          io::write_png(io::frame_path(p.report + "/actual", k), img);
        }
        const auto now = std::chrono::steady_clock::now();
        const std::string name = "frame " + std::to_string(k);
        std::string details = v.line;
        for (const std::string& n : p.notes) details += "\nnote: " + n;
        const std::string message = v.pass ? v.line : v.line.substr(v.line.rfind("FAIL ", 0) == 0 ? 5 : 0);
        cases.push_back({name, v.pass, message, details, std::chrono::duration<double>(now - last).count()});
        last = now;
        progress.update(static_cast<double>(cases.size()));
        std::cout << name << ": " << v.line << "\n";
        lines.push_back(name + ": " + v.line);
      },
      [] { return caught_signal() == 0; }, nullptr, [&](int k, const State& s) { states.keep(k, s); });
  progress.finish();
  if (caught_signal() != 0) return stopped();
  if (a.keep_actual)
    lines.push_back("to accept frame K's actual as an alternative: copy " + p.report +
                    "/actual/frame_K.png into the baseline as frame_K_N.png (the next free N), or run with "
                    "--update --add-alternative");
  return conclude(a, p, cases, lines, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
}

// SWISH_UPDATE_SNAPSHOTS=1 is --update, =alternative --update --add-alternative.
void apply_update_environment(SnapshotArgs& a) {
  const char* env = std::getenv("SWISH_UPDATE_SNAPSHOTS");
  const std::string v = env ? env : "";
  if (v.empty() || v == "0") return;
  if (v != "1" && v != "alternative")
    throw SceneError("SWISH_UPDATE_SNAPSHOTS=" + v +
                     ": expected 1 (replace the baselines) or alternative (add alternatives), or 0");
  a.update = true;
  a.add_alternative = a.add_alternative || v == "alternative";
}

int run_snapshot(const SnapshotArgs& a) {
  a.apply();
  const Plan p = plan_run(a);
  if (!a.junit.empty()) {
    const fs::path report = fs::absolute(p.report).lexically_normal(), junit = fs::absolute(a.junit).lexically_normal();
    if (std::mismatch(report.begin(), report.end(), junit.begin(), junit.end()).first == report.end())
      throw SceneError("--junit " + a.junit + ": inside the report folder " + p.report +
                       ", which each run replaces and a passing run removes");
    check_output_file("--junit", a.junit);
  }
  if (p.update)
    check_output_folder("--baseline", a.baseline);
  else
    snapshot::replace_report_folder("--report", p.report);
  if (!p.update && !p.mismatch.empty()) return run_mismatch(a, p);
  check_frame_memory(p.width, p.height, a.samples,
                     "--size " + std::to_string(p.width) + "x" + std::to_string(p.height));
  auto ctx = render::make_gl_context(render::parse_gl_backend(a.gl));
  const GlLimitsSeen gl = check_gl_options(*ctx, p.width, p.height, a.samples);
  render::RenderAssets assets = render::load_scene_assets(p.scene, gl.max_texture);
  render::Renderer renderer(*ctx, assets, {p.width, p.height, a.samples, render::shadow_map_for(p.width, p.height)});
  if (p.update) return run_update(a, p, renderer);
  if (p.existing &&
      (p.existing->gl_renderer != renderer.gl_renderer() || p.existing->gl_version != renderer.gl_version()))
    std::cout << "note: the baselines were made by " << p.existing->gl_renderer << ", " << p.existing->gl_version
              << "; this is " << renderer.gl_renderer() << ", " << renderer.gl_version() << "\n";
  return run_check(a, p, renderer);
}

}  // namespace

Runner add_snapshot(CLI::App& app) {
  auto a = std::make_shared<SnapshotArgs>();
  CLI::App* cmd = app.add_subcommand(
      "snapshot",
      "Compare rendered frames with stored baselines, saying whether the picture or the physics changed; or update "
      "them");
  add_scene_args(*cmd, *a);
  cmd->add_option("--baseline", a->baseline,
                  "Folder of baseline frames (frame_00015.png, alternatives frame_00015_1.png, ...), their states and "
                  "manifest.json")
      ->required();
  cmd->add_option("--frames", a->frames, "Frames to check, e.g. 0,15,40:45 (default: the baseline's, else 0)");
  add_frame_args(*cmd, *a, "320x180",
                 "Frame size WIDTHxHEIGHT (default: the baseline's, else 320x180), at most the GL's largest "
                 "renderbuffer and viewport (llvmpipe: 16384) and within the memory budget",
                 WithSamples::kNo);
  cmd->add_flag("--update", a->update,
                "Replace the baseline with this run's frames, states and manifest, removing stale alternatives (also "
                "SWISH_UPDATE_SNAPSHOTS=1)");
  cmd->add_flag("--add-alternative", a->add_alternative,
                "With --update: keep the baseline and add each frame that matches none of its images as the next "
                "alternative (frame_00015_1.png, ...) (also SWISH_UPDATE_SNAPSHOTS=alternative)")
      ->needs(cmd->get_option("--update"));
  cmd->add_option("--report", a->report,
                  "Folder for failed frames' captioned expected | actual | difference images and summary.txt, "
                  "replaced by each run and removed when all pass (default: BASELINE.report)");
  cmd->add_flag("--keep-actual", a->keep_actual,
                "Also write every actual frame into REPORT/actual, to accept one as an alternative (keeps the report)");
  cmd->add_option("--junit", a->junit, "Write JUnit XML here, one testcase per frame");
  cmd->add_option("--metric", a->metric,
                  "pixels: the fraction of pixels beyond --tolerance, at most --max-fraction; ssim: the structural "
                  "similarity of the luminance, at least --min-ssim in every 16 x 16 tile")
      ->check(CLI::IsMember({"pixels", "ssim"}))
      ->default_val("pixels");
  cmd->add_option("--tolerance", a->channel, "Per-channel tolerance, 0..1 of full scale")
      ->check(finite_number(0.0, 1.0))
      ->default_val(render::Tolerance{}.channel);
  cmd->add_option("--max-fraction", a->fraction, "Largest fraction of pixels allowed beyond the tolerance")
      ->check(finite_number(0.0, 1.0))
      ->default_val(render::Tolerance{}.fraction);
  cmd->add_option("--min-ssim", a->min_ssim,
                  "With --metric ssim: the least SSIM a 16 x 16 tile may have (0.99 passes rounding by a level, fails "
                  "one string fewer)")
      ->check(finite_number(-1.0, 1.0))
      ->default_val(render::kDefaultMinSsim);
  cmd->add_option("--physics-tolerance", a->physics_tolerance,
                  "Let a frame pass whose knots and balls are within this many metres of the baseline's when the "
                  "baseline's state, drawn now, matches the baseline")
      ->check(finite_number(0.0, 1e3));
  cmd->add_option("--mask", a->masks,
                  "With --update: a rectangle X,Y,WIDTH,HEIGHT of pixels comparisons ignore, recorded in the manifest "
                  "(repeat for more; none clears them; default: the baseline's own)");
  return [a, cmd] {
    a->size_given = cmd->get_option("--size")->count() > 0;
    a->fps_given = cmd->get_option("--fps")->count() > 0;
    a->frames_given = cmd->get_option("--frames")->count() > 0;
    apply_update_environment(*a);
    if (!a->masks.empty() && !a->update)
      throw SceneError("--mask: masks are recorded by --update (a check uses the baseline's)");
    return run_snapshot(*a);
  };
}

}  // namespace swish::cli
