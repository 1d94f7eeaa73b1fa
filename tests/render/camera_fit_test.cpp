// The default camera: every point it was fitted to lies inside the frame
// with the margin to spare on the tightest side (projected by the renderer's
// own camera transform), and the shipped scenes' and starters' nets fill a
// sensible part of the frame's width, for every named view and frame shape.

#include "scene/camera_fit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>
#include <sstream>

#include "render/camera.hpp"
#include "scene/scene_loader.hpp"
#include "scene/starter.hpp"

namespace swish {
namespace {

// The renderer's projection of p for this view at this aspect: NDC x, y.
Eigen::Vector2d project(const ViewSpec& v, double aspect, const Eigen::Vector3d& p) {
  render::Camera c;
  c.eye = v.eye_m.cast<float>();
  c.target = v.target_m.cast<float>();
  c.fov_deg = static_cast<float>(v.fov_deg);
  const Eigen::Vector4f clip =
      render::camera_view_proj(c, static_cast<float>(aspect)) * Eigen::Vector4d(p.x(), p.y(), p.z(), 1.0).cast<float>();
  return Eigen::Vector2d(clip.x() / clip.w(), clip.y() / clip.w());
}

// The widest |NDC| of the points, on x and y.
Eigen::Vector2d extent(const ViewSpec& v, double aspect, const Eigen::Matrix3Xd& pts) {
  Eigen::Vector2d m = Eigen::Vector2d::Zero();
  for (Eigen::Index k = 0; k < pts.cols(); ++k) m = m.cwiseMax(project(v, aspect, pts.col(k)).cwiseAbs());
  return m;
}

TEST(CameraFit, EveryPointInsideWithTheMarginOnTheTightestSide) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::Matrix3Xd pts(3, 50);
    for (Eigen::Index k = 0; k < pts.cols(); ++k) pts.col(k) = Eigen::Vector3d(u(rng), 0.3 * u(rng) + 1.0, u(rng));
    for (const std::string& name : camera_view_names())
      for (const double aspect : {16.0 / 9.0, 1.0, 0.5}) {
        ViewSpec v;
        v.framing = pts;
        v.camera_view = name;
        v = framed_view(v, aspect);
        const Eigen::Vector2d e = extent(v, aspect, pts);
        EXPECT_NEAR(e.maxCoeff(), 0.9, 2e-3) << name << " at aspect " << aspect;
        // Centred: the projection's far sides are as far out on the tightest axis.
        double lo = 1e9, hi = -1e9;
        const int axis = e.x() > e.y() ? 0 : 1;
        for (Eigen::Index k = 0; k < pts.cols(); ++k) {
          lo = std::min(lo, project(v, aspect, pts.col(k))[axis]);
          hi = std::max(hi, project(v, aspect, pts.col(k))[axis]);
        }
        EXPECT_NEAR(lo + hi, 0.0, 0.05) << name << " at aspect " << aspect;
      }
  }
}

TEST(CameraFit, AFixedTargetStaysAndTheEyeLooksAlongTheView) {
  ViewSpec v;
  v.framing = Eigen::Matrix3Xd::Random(3, 30);
  v.camera_view = "side";
  v.fit_target = false;
  v.target_m = Eigen::Vector3d(0.5, 0.0, 0.0);
  v = framed_view(v, 16.0 / 9.0);
  EXPECT_EQ(v.target_m, Eigen::Vector3d(0.5, 0.0, 0.0));
  EXPECT_NEAR((v.eye_m - v.target_m).normalized().dot(camera_view_direction("side")), 1.0, 1e-12);
  EXPECT_LE(extent(v, 16.0 / 9.0, v.framing).maxCoeff(), 0.9 + 1e-9);
}

// The net's projected width and height, as fractions of the frame's.
Eigen::Vector2d net_size(const Scene& s, double aspect) {
  const ViewSpec v = framed_view(s.view, aspect);
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e9), hi = -lo;
  for (Eigen::Index k = 0; k < s.model.rest_position_m.cols(); ++k) {
    const Eigen::Vector2d p = project(v, aspect, s.model.rest_position_m.col(k));
    lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  }
  return (hi - lo) / 2.0;
}

// (The goal, hoop and mesh starters set their eye: into the goal's open
// front, from the shooter's side, which no named view faces; a hoop's net
// is taller than wide, under a shot, and no fit makes it a third of the
// frame's width.)
// From the default view the net's width covers a third to nine tenths of the
// frame's; from every named view its larger side covers a fifth of that
// side of the frame (a hammock seen from its end is narrow, under the
// frame's legs and the ball's drop), and every point fitted to is inside.
TEST(CameraFit, ShippedScenesAndStartersFillASensiblePartOfTheFrame) {
  std::vector<std::pair<std::string, Scene>> scenes;
  for (const char* name : {"cloth", "goal_net", "hammock", "peer_net", "swing", "trampoline_round"})
    scenes.emplace_back(name, load_scene(std::string(SWISH_SOURCE_DIR) + "/scenes/" + name + ".toml"));
  for (const std::string& net : starter_nets())
    if (net != "goal" && net != "hoop" && net != "mesh")
      scenes.emplace_back("swish new --net " + net, load_scene_text(starter_scene(net), net));
  for (const auto& [name, scene] : scenes) {
    ASSERT_TRUE(scene.view.fit_eye) << name;
    for (const std::string& view : camera_view_names()) {
      Scene s = scene;
      s.view.camera_view = view;
      for (const double aspect : {16.0 / 9.0, 4.0 / 3.0}) {
        const Eigen::Vector2d size = net_size(s, aspect);
        const std::string what = name + " from " + view + " at aspect " + std::to_string(aspect);
        if (view == "three_quarter") {
          EXPECT_GE(size.x(), 1.0 / 3.0) << what;
          EXPECT_LE(size.x(), 0.9) << what;
        }
        EXPECT_GE(size.maxCoeff(), 0.2) << what;
        EXPECT_LE(extent(framed_view(s.view, aspect), aspect, s.view.framing).maxCoeff(), 0.9 + 1e-6) << what;
      }
    }
  }
}

// Whether the line from a to b passes inside an obstacle (sampled every
// centimetre, the last 10 cm before b aside).
bool passes_inside(const std::vector<Obstacle>& obstacles, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const double length = (b - a).norm() - 0.1;
  for (const Obstacle& o : obstacles)
    for (double t = 0.0; t < length; t += 0.01) {
      SurfacePoint sp;
      if (nearest_surface(o, a + (b - a).normalized() * t, 0.005, &sp) && sp.distance < 0.0) return true;
    }
  return false;
}

// The hoop without its camera: from +x (three_quarter, side) the named
// views would look through the backboard; the fit turns them round to the
// shooter's side, and from every named view the eye sees the net.
TEST(CameraFit, AViewThatAnObstacleBlocksIsTurnedRound) {
  std::ifstream in(std::string(SWISH_SOURCE_DIR) + "/scenes/hoop.toml");
  std::stringstream text;
  text << in.rdbuf();
  std::string toml = text.str();
  toml = toml.substr(0, toml.find("[camera]"));
  const std::string mesh = "\"../assets/nets/hoop_net.obj\"";
  std::string absolute = "\"";
  absolute += SWISH_SOURCE_DIR;
  absolute += "/assets/nets/hoop_net.obj\"";
  toml.replace(toml.find(mesh), mesh.size(), absolute);
  const Scene scene = load_scene_text(toml, "hoop without a camera");
  ASSERT_TRUE(scene.view.fit_eye);
  EXPECT_EQ(scene.view.view_turned, "x");
  EXPECT_LT(scene.view.eye_m.x(), 0.0);  // the shooter's side
  for (const std::string& view : camera_view_names()) {
    ViewSpec v = scene.view;
    v.camera_view = view;
    turn_from_obstacles(v, scene.model.obstacles, 16.0 / 9.0);
    const ViewSpec fitted = framed_view(v, 16.0 / 9.0);
    EXPECT_FALSE(passes_inside(scene.model.obstacles, fitted.eye_m, fitted.target_m)) << view;
    // Unturned, three_quarter and side look through the board.
    v.view_turned.clear();
    const ViewSpec straight = framed_view(v, 16.0 / 9.0);
    if (view == "three_quarter" || view == "side") {
      EXPECT_TRUE(passes_inside(scene.model.obstacles, straight.eye_m, straight.target_m)) << view;
    }
  }
  // Without obstacles nothing turns.
  const Scene basket = load_scene(std::string(SWISH_SOURCE_DIR) + "/scenes/cloth.toml");
  EXPECT_TRUE(basket.view.view_turned.empty());
}

TEST(CameraFit, TheReferenceBasketKeepsItsCamera) {
  const Scene s = load_scene(std::string(SWISH_SOURCE_DIR) + "/scenes/basket.toml");
  EXPECT_FALSE(s.view.fit_eye);
  EXPECT_EQ(framed_view(s.view, 1.0).eye_m, Eigen::Vector3d(8.0, 6.0, 8.0));
  EXPECT_EQ(s.view.target_m, s.net.origin_m);
}

}  // namespace
}  // namespace swish
