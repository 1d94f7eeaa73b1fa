// swish render SCENE -o DIR: PNG frames of the animation, and a video on request.

#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>
#include <tuple>

#include "engine/limits.hpp"
#include "engine/monitor.hpp"
#include "io/ffmpeg.hpp"
#include "io/frame_writer.hpp"
#include "io/process.hpp"
#include "render/renderer.hpp"
#include "render/scene_assets.hpp"
#include "scene/scene_loader.hpp"
#include "tools/frame_loop/frame_loop.hpp"
#include "tools/frame_loop/render_summary.hpp"
#include "tools/swish/commands.hpp"
#include "tools/swish/outputs.hpp"
#include "tools/swish/progress.hpp"
#include "tools/swish/report.hpp"
#include "tools/swish/stop_signals.hpp"

namespace swish::cli {

namespace {

struct RenderArgs : SceneArgs, FrameArgs {
  std::string out, frames, video, summary, label;
  double seconds = -1.0;
  bool force = false, quiet = false;
};

// "12 whole frames (0 to 11)", "no frame": the first `written` of `frames`.
std::string frames_text(const std::vector<int>& frames, int written) {
  if (written == 0) return "no frame";
  return std::to_string(written) + " whole frame" + (written == 1 ? "" : "s") + " (" + std::to_string(frames[0]) +
         " to " + std::to_string(frames[static_cast<std::size_t>(written) - 1]) + ")";
}

// Everything a run needs, found before any work and before anything is
// written: what can be wrong with the input is reported first.
struct RenderInputs {
  Scene scene;
  int width = 0, height = 0;
  std::vector<int> frames;  // to write, ascending
  std::unique_ptr<render::GlContext> ctx;
  render::RenderAssets assets;
};

RenderInputs check_inputs(const RenderArgs& a) {
  RenderInputs in;
  in.scene = load_scene_warned(a.scene, a.set);
  const Scene& scene = in.scene;
  std::tie(in.width, in.height) = parse_size(a.size);
  const int width = in.width, height = in.height;
  const double seconds = a.seconds >= 0 ? a.seconds : scene.duration_s;
  const std::string seconds_option = a.seconds >= 0 ? "--seconds " + num(a.seconds) : "";
  check_run_size(scene, seconds, seconds_option);
  const int total = frame_count(seconds, a.fps, a.seconds >= 0 ? seconds_option : "simulation.duration_s");
  const std::string source = a.seconds >= 0 ? seconds_option : "simulation.duration_s";
  if (a.frames.empty())
    for (int k = 0; k < total; ++k) in.frames.push_back(k);
  else
    in.frames = parse_frame_list(a.frames, total, source);
  if (!a.video.empty() && in.frames.back() - in.frames.front() + 1 != static_cast<int>(in.frames.size()))
    throw SceneError("--video " + a.video + ": a video needs consecutive frames; --frames " + a.frames + " has gaps");
  if (!a.video.empty() && io::find_ffmpeg().empty())
    throw SceneError("--video " + a.video +
                     ": needs the ffmpeg program, which is not on PATH (apt-get install ffmpeg)");
  check_frame_memory(width, height, a.samples, "--size " + a.size);
  in.ctx = render::make_gl_context(render::parse_gl_backend(a.gl));
  const GlLimitsSeen gl = check_gl_options(*in.ctx, width, height, a.samples);
  in.assets = render::load_scene_assets(scene, gl.max_texture);
  return in;
}

// The summary's fields the run knows before it starts.
frames::RenderSummary summary_of(const RenderArgs& a, const RenderInputs& in) {
  frames::RenderSummary summary;
  summary.scene = a.scene;
  summary.set = a.set;
  summary.label = a.label;
  summary.fps = a.fps;
  summary.width = in.width;
  summary.height = in.height;
  summary.first_frame = in.frames.front();
  summary.frames_expected = static_cast<int>(in.frames.size());
  return summary;
}

// After the frames: the video, when asked for.
int encode_if_asked(const RenderArgs& a, int first, int written) {
  if (a.video.empty()) return kExitOk;
  try {
    io::encode_video(a.out, first, written, a.fps, a.video, [] { return stop_requested() != 0; });
  } catch (const io::Stopped&) {
    std::cerr << "swish render: " << caught_what() << " while encoding; no video written (the frames are in " << a.out
              << ")\n";
    return 128 + caught_signal();
  }
  std::cout << "video       " << a.video << " (H.264, " << a.fps << " fps)\n";
  return kExitOk;
}

int run_render(const RenderArgs& a) {
  a.apply();
  RenderInputs in = check_inputs(a);
  const Scene& scene = in.scene;
  const int width = in.width, height = in.height;
  const std::vector<int>& frames = in.frames;
  const int first = frames.front(), last = frames.back();
  OutputFolder folder("-o", a.out, a.force);
  // After the folder, which they may be in (swish compare puts the summary there).
  if (!a.video.empty()) check_output_file("--video", a.video, {".mp4"});
  if (!a.summary.empty()) check_output_file("--summary", a.summary);
  folder.clear_earlier_run({a.summary});

  render::Renderer renderer(*in.ctx, in.assets, {width, height, a.samples, 2048});
  io::FrameWriter writer(a.out, 2, 4);
  Progress progress("render", static_cast<int>(frames.size()), "frames");
  const auto start = std::chrono::steady_clock::now();
  int rendered = 0;
  frames::RenderSummary summary = summary_of(a, in);
  frames::RunStats stats;
  // Ends the run: every queued frame on disk, the summary written.
  auto conclude = [&](const std::string& status, const std::string& message) {
    progress.finish();
    writer.finish();
    summary.status = status;
    summary.message = message;
    summary.frames_written = writer.written();
    summary.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    summary.steps = stats.steps;
    summary.simulated_s = stats.t_s;
    summary.simulation_wall_s = stats.simulation_wall_s;
    summary.final_energy_j = stats.energy_j;
    if (summary.frames_written > 0) folder.keep();
    if (!a.summary.empty()) frames::write_render_summary(a.summary, summary);
  };
  try {
    frames::render_frames(
        scene, renderer, a.fps, frames,
        [&](int k, io::Image img) {
          writer.submit(k, std::move(img));
          ++rendered;
          if (!a.quiet) progress.update(rendered);
        },
        [&] { return caught_signal() == 0; }, &stats);
  } catch (const InstabilityError& e) {
    conclude("unstable", e.what());
    std::cerr << "swish render: wrote " << frames_text(frames, writer.written()) << " up to the last good state\n";
    throw;
  } catch (const StopRequested&) {
  }
  if (caught_signal() != 0) {
    conclude("interrupted", "");
    std::cerr << "swish render: " << caught_what() << "; wrote " << frames_text(frames, writer.written()) << " in "
              << a.out << "\n";
    return 128 + caught_signal();
  }
  conclude("ok", "");
  const double wall = summary.wall_s;
  std::cout << "frames      " << writer.written() << " (" << first << " to " << last << ") of " << width << " x "
            << height << " in " << a.out << "\n";
  std::cout << "wall        " << wall << " s (" << (wall > 0 ? rendered / wall : 0.0) << " frames/s)\n";
  std::cout << "gl          " << render::gl_backend_name(in.ctx->backend()) << ": " << renderer.gl_renderer() << ", "
            << renderer.gl_version();
  if (!in.ctx->fallback_reason.empty()) std::cout << " (auto: " << in.ctx->fallback_reason << ")";
  std::cout << "\n";
  return encode_if_asked(a, first, writer.written());
}

}  // namespace

Runner add_render(CLI::App& app) {
  auto a = std::make_shared<RenderArgs>();
  CLI::App* cmd =
      app.add_subcommand("render", "Render PNG frames of a scene headless (OpenGL under OSMesa), optionally a video");
  add_scene_args(*cmd, *a);
  cmd->add_option("-o,--output", a->out, "Folder for frame_00000.png, ...")->required();
  add_seconds_arg(*cmd, a->seconds);
  add_frame_args(*cmd, *a, "1280x720",
                 "Frame size WIDTHxHEIGHT, at most the GL's largest renderbuffer and viewport (llvmpipe: 16384) and "
                 "within the memory budget",
                 WithSamples::kYes);
  cmd->add_option(
      "--frames", a->frames,
      "Render only these frames, e.g. 5 or 0,15,40:45 (ranges inclusive; the simulation still runs from 0)");
  cmd->add_option("--video", a->video, "Also encode the frames to this video file (H.264 .mp4) with ffmpeg");
  cmd->add_option("--label", a->label,
                  "A name for this run, recorded in the --summary (swish compare labels its tiles with it)");
  cmd->add_option("--summary", a->summary,
                  "Write a JSON summary of the run to this file: frames written, steps, simulated and wall time, "
                  "how it ended (ok, unstable with the monitor's message, interrupted), final energy");
  cmd->add_flag("--force", a->force,
                "Replace the earlier run in a folder that is not empty (its frames are removed once every input is "
                "checked, so the folder holds this run alone)");
  cmd->add_flag("-q,--quiet", a->quiet, "No progress bar");
  return [a] { return run_render(*a); };
}

}  // namespace swish::cli
