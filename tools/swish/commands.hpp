#pragma once
// The swish subcommands: each registers its options on the CLI and runs.

#include <CLI/CLI.hpp>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "render/gl_context.hpp"
#include "scene/scene_loader.hpp"

namespace swish::cli {

// Exit codes scripts can trust.
inline constexpr int kExitOk = 0;
inline constexpr int kExitUnstable = 1;         // the stability monitor stopped the run
inline constexpr int kExitBadInput = 2;         // bad scene, option or file; nothing produced
inline constexpr int kExitFailure = 3;          // the run failed for another reason (I/O)
inline constexpr int kExitSnapshotsDiffer = 4;  // swish snapshot: a frame differs from its baseline

// Options every subcommand that reads a scene has.
struct SceneArgs {
  std::string scene;
  std::vector<std::string> set;
  int threads = 0;            // 0: one per core
  std::string memory_budget;  // "8G"; "": SWISH_MEMORY_BUDGET or a quarter of the machine's
  // Applies the options that are not the scene's (thread count, memory budget).
  void apply() const;
};
void add_scene_args(CLI::App& cmd, SceneArgs& args);

// --frames as render and snapshot take it: "0,15,40:45" -> {0, 15, 40, 41,
// ..., 45}, sorted, unique, each below `total` (the run's frame count, from
// `source`: "--seconds 3" or "simulation.duration_s"). Throws SceneError.
std::vector<int> parse_frame_list(const std::string& s, int total, const std::string& source);

// load_scene, printing the scene's warnings (keys that do nothing) to
// standard error, each once per process.
Scene load_scene_warned(const std::string& path, const std::vector<std::string>& set);

// The frame options render, snapshot and compare share: one text, one
// check and one default each. The default size differs by command (a frame
// to publish, a snapshot, a tile), and so does the size's help text.
struct FrameArgs {
  std::string size, gl = "auto";
  int fps = 30, samples = 4;
};
enum class WithSamples { kNo, kYes };
void add_frame_args(CLI::App& cmd, FrameArgs& args, const std::string& default_size, const std::string& size_help,
                    WithSamples samples);

// --crf and --preset, the video's quality, as render and compare take them.
void add_video_quality_args(CLI::App& cmd, int& crf, std::string& preset);

// --seconds, as render and compare take it (-1: the scene's duration).
void add_seconds_arg(CLI::App& cmd, double& seconds);

// Registers a subcommand; `run` is called when it is chosen and gives the exit code.
using Runner = std::function<int()>;
Runner add_check(CLI::App& app);
Runner add_simulate(CLI::App& app);
Runner add_render(CLI::App& app);
Runner add_snapshot(CLI::App& app);
Runner add_accuracy(CLI::App& app);
Runner add_compare(CLI::App& app);
Runner add_keys(CLI::App& app);
Runner add_new(CLI::App& app);

// A check for a floating-point option: a finite number from lo to hi (NaN,
// inf and text refused with one short line that states the limits).
CLI::Validator finite_number(double lo, double hi);

// Refuses a run of `seconds` of the scene that no run could finish (the
// work estimate of limits.hpp past kMaxWork), blaming `option` when the
// time came from it ("--seconds 1e7"), else the scene's dt_s.
void check_run_size(const Scene& scene, double seconds, const std::string& option);

// The frames of a run of `seconds` at `fps`, refusing more than kMaxFrames.
inline constexpr std::int64_t kMaxFrames = 10'000'000;
int frame_count(double seconds, int fps, const std::string& option);

// Refuses frames of w x h with `samples` MSAA samples whose buffers (the
// multisampled framebuffer, the frames queued for encoding) would exceed
// the memory budget.
void check_frame_memory(int width, int height, int samples, const std::string& option);

// Checks --size and --samples against what the GL context can do (its
// largest renderbuffer, viewport and texture; GL_MAX_SAMPLES), before any
// work. Throws SceneError naming the option and the limit.
struct GlLimitsSeen {
  int max_samples, max_side, max_texture;
};
GlLimitsSeen check_gl_options(const render::GlContext& ctx, int width, int height, int samples);

// "1280x720" -> {1280, 720}; throws SceneError naming --size.
std::pair<int, int> parse_size(const std::string& s);

}  // namespace swish::cli
