#pragma once
// TOML scene files -> Model. Every value's unit is in its key (dt_s, mass_kg).

#include <Eigen/Core>
#include <array>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "engine/model.hpp"
#include "engine/net_builder.hpp"
#include "scene/scene_error.hpp"  // IWYU pragma: export (what the loader throws)

namespace swish {

// How the scene is shown: plain data for the renderer's view.
struct ViewSpec {
  Eigen::Vector3d eye_m{8.0, 6.0, 8.0};                             // camera position
  Eigen::Vector3d target_m{2.0, 1.0, 2.0};                          // what it looks at
  double fov_deg = 45.0;                                            // vertical field of view
  std::array<bool, kSpringKinds> draw_springs{true, false, false};  // structural, shear, bending
  bool draw_knots = true;
  double string_radius_m = 0.012, knot_radius_m = 0.02;
  Eigen::Vector3d string_color{0.93, 0.93, 0.88}, knot_color{0.85, 0.25, 0.15}, frame_color{0.72, 0.74, 0.78};
  double ground_tile_m = 2.0;                    // one repeat of the ground texture per this many metres
  std::vector<Eigen::Vector3d> obstacle_colors;  // one per Model::obstacles
  // The default camera (scene/camera_fit.hpp): where camera.eye_m is not
  // given, the eye (and unless given the target) is fitted to `framing`
  // from `camera_view`'s direction; eye_m and target_m then hold the fit
  // for a 16:9 frame, and framed_view() refits them to the frame drawn.
  std::string camera_view = "three_quarter";
  bool fit_eye = true, fit_target = true;
  Eigen::Matrix3Xd framing;  // the net at rest, the frame, the throws' flights
  // camera_view's direction, turned round in x and/or z where an obstacle
  // stood between the eye and what it looks at ("x", "z", "x and z";
  // empty: as named).
  std::string view_turned;
};

// An asset file the scene names: its path (resolved against the scene
// file's folder) and the key that named it, for messages; or, where the
// scene names none, swish's own (key empty; `data` names swish's data
// folder and how it was chosen: scene/data_dir.hpp).
struct AssetRef {
  std::string path, key, data;
  std::string where;  // "file:line:col: " or "--set ...: " of the key
};

struct SceneAssets {
  AssetRef ball_mesh, ball_texture, frame_mesh, ground_texture;
  // Every asset with the name of its role ("ball_mesh"): what a consumer
  // of all of them (the snapshot manifest's hashes) walks.
  std::vector<std::pair<std::string, const AssetRef*>> all() const {
    return {{"ball_mesh", &ball_mesh},
            {"ball_texture", &ball_texture},
            {"frame_mesh", &frame_mesh},
            {"ground_texture", &ground_texture}};
  }
};

struct Scene {
  std::string path;  // the file it came from
  Model model;
  NetSpec net;              // what the net was built from
  double duration_s = 5.0;  // simulated time a run covers unless told otherwise
  double settle_s = 0.0;    // the net settled this long before time 0 (done by the loader)
  ViewSpec view;
  SceneAssets assets;
  // Where some keys a command may blame were given: "simulation.dt_s" ->
  // "file:line:col: " or "--set ...: " (absent: the default).
  std::map<std::string, std::string> located;
  // What the scene sets that does nothing ("file:line:col: net.faces does
  // nothing on a flat net ..."), for the commands to print.
  std::vector<std::string> warnings;
  // Why each effect is on or off: "the scene", "--set", "default",
  // "default: no balls", ...
  std::array<std::string, kEffectCount> effect_why;
  // How many knots each pin took: the named sets ("\"top\"") and the
  // selectors ("pin_boxes[0]"), in the scene's order; for a mesh net, the
  // rule its springs came by (quads, triangles), for check to say.
  std::vector<std::pair<std::string, std::size_t>> pin_counts;
  std::string weave_rule;
  // How near each throw whose launch was solved passes its target.
  std::vector<std::string> shot_notes;
};

// Loads a scene, applying `overrides` ("key.path=value", as --set gives them)
// on top of the file before validating. Throws SceneError.
Scene load_scene(const std::string& path, const std::vector<std::string>& overrides = {});

// Loads from text (tests); `name` stands in for the file name in messages.
Scene load_scene_text(const std::string& text, const std::string& name, const std::vector<std::string>& overrides = {});

}  // namespace swish
