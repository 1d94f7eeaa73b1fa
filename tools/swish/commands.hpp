#pragma once
// The swish subcommands: each registers its options on the CLI and runs.

#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

namespace swish::cli {

// Exit codes scripts can trust.
inline constexpr int kExitOk = 0;
inline constexpr int kExitUnstable = 1;   // the stability monitor stopped the run
inline constexpr int kExitBadInput = 2;   // bad scene, option or file; nothing produced
inline constexpr int kExitFailure = 3;    // the run failed for another reason (I/O)
inline constexpr int kExitSnapshotsDiffer = 4;  // swish snapshot: a frame differs from its baseline

// Options every subcommand that reads a scene has.
struct SceneArgs {
  std::string scene;
  std::vector<std::string> set;
  int threads = 0;  // 0: one per core
  // Applies the options that are not the scene's (thread count).
  void apply() const;
};
void add_scene_args(CLI::App& cmd, SceneArgs& args);

// Registers a subcommand; `run` is called when it is chosen and gives the exit code.
using Runner = std::function<int()>;
Runner add_check(CLI::App& app);
Runner add_simulate(CLI::App& app);
Runner add_render(CLI::App& app);
Runner add_snapshot(CLI::App& app);
Runner add_accuracy(CLI::App& app);
Runner add_compare(CLI::App& app);

// "1280x720" -> {1280, 720}; throws SceneError naming --size.
std::pair<int, int> parse_size(const std::string& s);

// Makes the output folder `dir` (given as `option`), refusing one that is not
// empty unless `force`; throws SceneError naming the option.
void prepare_output_folder(const std::string& option, const std::string& dir, bool force);

}  // namespace swish::cli
