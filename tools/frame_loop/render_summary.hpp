#pragma once
// A render run in a few numbers, as `swish render --summary FILE` writes it
// and `swish compare` reads it back: what was rendered, how far the
// simulation got, what it cost, and how it ended. One type, one JSON form.

#include <cstdint>
#include <string>
#include <vector>

namespace swish::frames {

struct RenderSummary {
  std::string scene;             // the scene file, as given
  std::vector<std::string> set;  // the --set list, in order
  std::string label;             // --label, or ""
  std::string status = "ok";     // ok | unstable | interrupted
  int fps = 0, width = 0, height = 0;
  int first_frame = 0, frames_expected = 0, frames_written = 0;
  std::int64_t steps = 0;
  double simulated_s = 0.0;        // how far the simulation got
  double wall_s = 0.0;             // the whole run
  double simulation_wall_s = 0.0;  // simulating alone (not drawing or encoding)
  double final_energy_j = 0.0;
  std::string message;  // the stability monitor's, when unstable

  // The simulation's cost: wall ms per simulated second (0 before any step).
  double simulation_ms_per_simulated_s() const {
    return simulated_s > 0.0 ? 1000.0 * simulation_wall_s / simulated_s : 0.0;
  }
};

// The JSON text (keys in the order above, the cost among them).
std::string to_json(const RenderSummary& summary);

// Parses that text; `where` names it in errors. Throws SceneError saying
// what is missing or malformed.
RenderSummary parse_render_summary(const std::string& text, const std::string& where);

// Writes the file whole (io::write_text_whole).
void write_render_summary(const std::string& path, const RenderSummary& summary);

// Reads DIR/summary.json; throws SceneError naming the folder when there is
// none, or the file when it is not a summary.
RenderSummary read_render_summary_in(const std::string& dir);

}  // namespace swish::frames
