#pragma once
// swish compare, in two halves that run apart or together: a plan (every
// combination of the --vary values is one variant, each a `swish render`
// command of its own) and an assembly (the variants' frame folders, tiled
// into one labelled video with ffmpeg). The local path runs the plan's
// commands itself, then assembles; --plan and --assemble expose the halves.

#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace swish::cli::compare {

// One --vary: a scene key and the values it takes.
struct Vary {
  std::string key;
  std::vector<std::string> values;
};
// "key.path=v1,v2,..." -> Vary. Throws SceneError naming the --vary.
Vary parse_vary(const std::string& spec);

// One combination: the --set list that makes it (the common --set values
// first, then one per --vary), its label ("damper 150, RK4") and a folder
// name ("03_damper_150_integrator_rk4").
struct Variant {
  std::vector<std::string> set;
  std::string label, name;
};
// Every combination, the first --vary changing slowest.
std::vector<Variant> variants(const std::vector<std::string>& base_set, const std::vector<Vary>& varies);

// What every variant renders alike.
struct RenderSpec {
  std::string swish;  // the swish program, a full path
  std::string scene;  // a full path
  double seconds = -1.0;
  int fps = 30, samples = 4;
  std::string size, gl;
};
// The `swish render` command of one variant, writing its frames and
// summary.json (with the variant's label) into `dir`.
std::vector<std::string> render_command(const RenderSpec& spec, const Variant& v, const std::string& dir);
// The command as one POSIX shell line (each word single-quoted when needed).
std::string shell_line(const std::vector<std::string>& argv);

// A variant's outcome, read back from its folder's summary.json.
struct Result {
  std::string dir;
  std::vector<std::pair<std::string, std::string>> set;  // key -> value, as --set gave them
  std::string status, message, given_label;  // given_label: swish render --label
  int fps = 0, width = 0, height = 0, first = 0, expected = 0, written = 0;
  long long steps = 0;
  double simulated_s = 0, wall_s = 0, ms_per_simulated_s = 0, energy_j = 0;
  // Set by layout():
  std::string label;
  int row = 0, column = 0;
};
// Throws SceneError naming the folder when it has no readable summary.
Result read_result(const std::string& dir);

// Places each result by the settings that differ between them: rows for
// the first setting that varies, columns for the rest; and labels it with
// its given label or else by those settings ("damper 150", "RK4, dt
// 0.004"). Returns {rows, columns}.
std::pair<int, int> layout(std::vector<Result>& results);

// The summary tables: CSV and Markdown, each written whole.
void write_tables(const std::vector<Result>& results, const std::string& csv, const std::string& md);
std::string markdown_table(const std::vector<Result>& results);

// Tiles the results' frames into `out` (H.264, yuv420p, even dimensions)
// and, when `gif` is not empty, a GIF (palettegen/paletteuse). A variant the
// stability monitor stopped keeps its last good frame, marked UNSTABLE with
// the simulated time. `progress(frames done, total)` is called as ffmpeg
// goes. `cost` false leaves the measured cost off the tiles, so that the
// video is the same bit for bit from run to run. Throws std::runtime_error
// with ffmpeg's complaint.
void assemble(const std::vector<Result>& results, int rows, int columns, const std::string& out,
              const std::string& gif, bool cost, const std::function<void(int, int)>& progress);

// Frames the folder holds now (frame_*.png, whole ones only).
int count_frames(const std::string& dir);

}  // namespace swish::cli::compare
