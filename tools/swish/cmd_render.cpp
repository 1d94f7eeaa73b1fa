// swish render SCENE -o DIR: PNG frames of the animation, and a video on request.

#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>
#include <tuple>

#include "engine/limits.hpp"
#include "engine/monitor.hpp"
#include "io/ffmpeg.hpp"
#include "io/frame_writer.hpp"
#include "io/process.hpp"
#include "io/video_encoder.hpp"
#include "render/caption.hpp"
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
  std::string out, frames, video, summary, label, preset;
  int crf = -1;
  double seconds = -1.0;
  bool force = false, quiet = false, out_given = false, caption = false;

  io::VideoSettings video_settings() const { return {fps, crf, preset}; }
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
  const io::VideoFormat* video = nullptr;
  std::unique_ptr<render::GlContext> ctx;
  render::RenderAssets assets;
  std::optional<render::Caption> caption;  // --caption: the --label on each frame
};

// What -o, --video, --crf and --preset ask for, and whether it can be done.
void check_outputs(const RenderArgs& a, RenderInputs& in) {
  if (!a.out_given && a.video.empty())
    throw SceneError("nothing to write: give -o DIR for PNG frames, --video FILE for a video, or both");
  if (a.video.empty()) {
    if (a.crf >= 0 || !a.preset.empty())
      throw SceneError(std::string(a.crf >= 0 ? "--crf" : "--preset") +
                       " sets the quality of the --video, and no --video was given");
    return;
  }
  in.video = io::video_format_for(a.video);
  if (in.video == nullptr)
    throw SceneError("--video " + a.video + ": swish writes " + io::video_extensions() +
                     " (the container and codec follow the extension)");
  const std::string problem = io::video_settings_problem(*in.video, a.video_settings());
  if (!problem.empty()) throw SceneError(problem);
  if (in.frames.back() - in.frames.front() + 1 != static_cast<int>(in.frames.size()))
    throw SceneError("--video " + a.video + ": a video needs consecutive frames; --frames " + a.frames + " has gaps");
  if (io::find_ffmpeg().empty())
    throw SceneError("--video " + a.video +
                     ": needs the ffmpeg program, which is not on PATH (apt-get install ffmpeg)");
}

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
  check_outputs(a, in);
  if (a.caption) {
    if (a.label.empty()) throw SceneError("--caption draws the --label on the frames, and no --label was given");
    in.caption.emplace(a.label, width, height);
  }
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

// Where a run's frames go: PNG files in -o's folder, the --video's encoder, or both.
struct Sinks {
  std::optional<OutputFolder> folder;
  std::optional<io::FrameWriter> writer;
  std::unique_ptr<io::VideoEncoder> video;
  int rendered = 0;

  int written() const { return writer ? writer->written() : 0; }
  // Frames done: drawn, and encoded when there is a video.
  int done() { return video ? std::min(rendered, video->encoded()) : rendered; }
  void take(int k, io::Image img) {
    if (writer) {
      if (video) video->submit(img);  // a copy: the PNG writer keeps the image
      writer->submit(k, std::move(img));
    } else if (video) {
      video->submit(std::move(img));
    }
    ++rendered;
  }
};

// What the run says it wrote, on standard output.
void print_written(const RenderArgs& a, const RenderInputs& in, const Sinks& sinks, double wall,
                   const std::string& gl_line) {
  const std::vector<int>& frames = in.frames;
  if (sinks.writer)
    std::cout << "frames      " << sinks.written() << " (" << frames.front() << " to " << frames.back() << ") of "
              << in.width << " x " << in.height << " in " << a.out << "\n";
  if (sinks.video)
    std::cout << "video       " << a.video << " (" << io::video_summary(*in.video, a.video_settings()) << ", "
              << sinks.rendered << " frames of " << in.width << " x " << in.height << ")\n";
  std::cout << "wall        " << wall << " s (" << (wall > 0 ? sinks.rendered / wall : 0.0) << " frames/s, drawing"
            << (sinks.writer ? ", PNG" : "") << (sinks.video ? ", video" : "") << " included)\n";
  std::cout << "gl          " << gl_line << "\n";
}

int run_render(const RenderArgs& a) {
  a.apply();
  RenderInputs in = check_inputs(a);
  const Scene& scene = in.scene;
  const std::vector<int>& frames = in.frames;
  Sinks sinks;
  if (a.out_given) sinks.folder.emplace("-o", a.out, a.force);
  // After the folder, which they may be in (swish compare puts the summary there).
  if (!a.video.empty()) check_output_file("--video", a.video);
  if (!a.summary.empty()) check_output_file("--summary", a.summary);
  if (sinks.folder) sinks.folder->clear_earlier_run({a.summary});

  render::Renderer renderer(*in.ctx, in.assets,
                            {in.width, in.height, a.samples, render::shadow_map_for(in.width, in.height)});
  if (sinks.folder) sinks.writer.emplace(a.out, 2, 4);
  if (in.video)
    sinks.video = std::make_unique<io::VideoEncoder>(a.video, *in.video, a.video_settings(), in.width, in.height);
  Progress progress("render", static_cast<int>(frames.size()), "frames");
  const auto start = std::chrono::steady_clock::now();
  frames::RenderSummary summary = summary_of(a, in);
  frames::RunStats stats;
  // Ends the run: every queued frame on disk, the summary written.
  auto conclude = [&](const std::string& status, const std::string& message) {
    progress.finish();
    if (sinks.writer) sinks.writer->finish();
    summary.status = status;
    summary.message = message;
    summary.frames_written = sinks.written();
    summary.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    summary.steps = stats.steps;
    summary.simulated_s = stats.t_s;
    summary.simulation_wall_s = stats.simulation_wall_s;
    summary.final_energy_j = stats.energy_j;
    if (summary.frames_written > 0) sinks.folder->keep();
    if (!a.summary.empty()) frames::write_render_summary(a.summary, summary);
  };
  const std::string no_video = sinks.video ? "; no video written" : "";
  try {
    frames::render_frames(
        scene, renderer, a.fps, frames,
        [&](int k, io::Image img) {
          if (in.caption) in.caption->draw(img);
          sinks.take(k, std::move(img));
          if (!a.quiet) progress.update(sinks.done());
        },
        [&] { return caught_signal() == 0; }, &stats);
    if (sinks.video && caught_signal() == 0)
      sinks.video->finish(
          [&](int encoded) {
            if (!a.quiet) progress.update(encoded);
          },
          [&] { return caught_signal() != 0; });
  } catch (const InstabilityError& e) {
    conclude("unstable", e.what());
    std::cerr << "swish render: wrote " << frames_text(frames, sinks.written()) << " up to the last good state"
              << no_video << "\n";
    throw;
  } catch (const StopRequested&) {
  } catch (const io::Stopped&) {
  } catch (const std::runtime_error& e) {
    conclude("failed", e.what());
    throw;
  }
  if (caught_signal() != 0) {
    conclude("interrupted", "");
    std::cerr << "swish render: " << caught_what() << "; wrote " << frames_text(frames, sinks.written())
              << (sinks.writer ? " in " + a.out : "") << no_video << "\n";
    return 128 + caught_signal();
  }
  conclude("ok", "");
  std::string gl_line = std::string(render::gl_backend_name(in.ctx->backend())) + ": " + renderer.gl_renderer() + ", " +
                        renderer.gl_version();
  if (!in.ctx->fallback_reason.empty()) gl_line += " (auto: " + in.ctx->fallback_reason + ")";
  print_written(a, in, sinks, summary.wall_s, gl_line);
  return kExitOk;
}

}  // namespace

void add_video_quality_args(CLI::App& cmd, int& crf, std::string& preset) {
  cmd.add_option("--crf", crf,
                 "The video's quality, lower is better: H.264 0 to 51 (default 18), VP9 0 to 63 (default 24); "
                 "the defaults keep 1-pixel strings visible at 640x360")
      ->check(CLI::Range(0, 63));
  cmd.add_option("--preset", preset,
                 std::string("The encoder's speed against file size: ultrafast ... veryslow (default ") +
                     io::kDefaultPreset + "; x264's names, mapped onto VP9's speeds)");
}

Runner add_render(CLI::App& app) {
  auto a = std::make_shared<RenderArgs>();
  CLI::App* cmd =
      app.add_subcommand("render", "Render PNG frames of a scene headless (OpenGL under OSMesa), optionally a video");
  add_scene_args(*cmd, *a);
  CLI::Option* out =
      cmd->add_option("-o,--output", a->out,
                      "Folder for the PNG frames frame_00000.png, ... (without it, --video alone: no PNG is written)");
  add_seconds_arg(*cmd, a->seconds);
  add_frame_args(*cmd, *a, "1280x720",
                 "Frame size WIDTHxHEIGHT, at most the GL's largest renderbuffer and viewport (llvmpipe: 16384) and "
                 "within the memory budget",
                 WithSamples::kYes);
  cmd->add_option(
      "--frames", a->frames,
      "Render only these frames, e.g. 5 or 0,15,40:45 (ranges inclusive; the simulation still runs from 0)");
  cmd->add_option("--video", a->video,
                  "Encode the frames into this video with ffmpeg while they are drawn; the extension picks the "
                  "format: .mp4 (H.264), .mkv (H.264), .webm (VP9), .mov (ProRes 422 HQ), .gif (a palette for "
                  "each frame, at most 50 fps)");
  add_video_quality_args(*cmd, a->crf, a->preset);
  cmd->add_option("--label", a->label,
                  "A name for this run, recorded in the --summary (swish compare labels its tiles with it)");
  cmd->add_flag("--caption", a->caption,
                "Draw the --label on each frame, top left, white on a translucent box (as swish compare's tiles)");
  cmd->add_option("--summary", a->summary,
                  "Write a JSON summary of the run to this file: frames written, steps, simulated and wall time, "
                  "how it ended (ok, unstable with the monitor's message, interrupted), final energy");
  cmd->add_flag("--force", a->force,
                "Replace the earlier run in a folder that is not empty (its frames are removed once every input is "
                "checked, so the folder holds this run alone)");
  cmd->add_flag("-q,--quiet", a->quiet, "No progress bar");
  return [a, out] {
    a->out_given = out->count() > 0;
    return run_render(*a);
  };
}

}  // namespace swish::cli
