#include "tools/frame_loop/render_summary.hpp"

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "io/text_io.hpp"
#include "scene/scene_error.hpp"

namespace swish::frames {

std::string to_json(const RenderSummary& r) {
  nlohmann::ordered_json j;
  j["scene"] = r.scene;
  j["set"] = r.set;
  j["label"] = r.label;
  j["status"] = r.status;
  j["fps"] = r.fps;
  j["width"] = r.width;
  j["height"] = r.height;
  j["first_frame"] = r.first_frame;
  j["frames_expected"] = r.frames_expected;
  j["frames_written"] = r.frames_written;
  j["steps"] = r.steps;
  j["simulated_s"] = r.simulated_s;
  j["wall_s"] = r.wall_s;
  j["simulation_wall_s"] = r.simulation_wall_s;
  j["simulation_ms_per_simulated_s"] = r.simulation_ms_per_simulated_s();
  j["final_energy_j"] = r.final_energy_j;
  j["message"] = r.message;
  return j.dump(2) + "\n";
}

RenderSummary parse_render_summary(const std::string& text, const std::string& where) {
  RenderSummary r;
  try {
    const nlohmann::json j = nlohmann::json::parse(text);
    r.scene = j.value("scene", "");
    r.set = j.at("set").get<std::vector<std::string>>();
    r.label = j.value("label", "");
    r.status = j.at("status");
    r.fps = j.at("fps");
    r.width = j.at("width");
    r.height = j.at("height");
    r.first_frame = j.at("first_frame");
    r.frames_expected = j.at("frames_expected");
    r.frames_written = j.at("frames_written");
    r.steps = j.at("steps");
    r.simulated_s = j.at("simulated_s");
    r.wall_s = j.at("wall_s");
    r.simulation_wall_s = j.at("simulation_wall_s");
    r.final_energy_j = j.at("final_energy_j");
    r.message = j.at("message");
  } catch (const nlohmann::json::exception& e) {
    throw SceneError(where + ": not a summary swish render wrote: " + e.what());
  }
  return r;
}

void write_render_summary(const std::string& path, const RenderSummary& summary) {
  io::write_text_whole(path, to_json(summary));
}

RenderSummary read_render_summary_in(const std::string& dir) {
  const std::string path = dir + "/summary.json";
  std::ifstream in(path);
  if (!in)
    throw SceneError(dir + ": no summary.json (is it a folder `swish render --summary` wrote, and did it finish?)");
  std::stringstream text;
  text << in.rdbuf();
  return parse_render_summary(text.str(), path);
}

}  // namespace swish::frames
