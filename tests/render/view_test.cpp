// The view: what of the model and state a frame shows.

#include "render/view.hpp"

#include <gtest/gtest.h>

#include "scene/scene_loader.hpp"

namespace swish::render {
namespace {

const std::string kBasket = std::string(SWISH_SOURCE_DIR) + "/scenes/basket.toml";

TEST(View, DrawsTheChosenSpringKindsKnotsFrameAndBalls) {
  const Scene sc = load_scene(kBasket);
  State s = initial_state(sc.model);
  spawn_ball(sc.model, s);
  const DrawList d = make_draw_list(sc.model, s, sc.view);
  EXPECT_EQ(d.segments.size(), sc.model.springs[0].size());  // structural only by default
  // A sphere at each of the frame's 8 distinct capsule ends (4 rim corners,
  // 4 leg feet), drawn like knots in the frame's colour, then the knots.
  EXPECT_EQ(d.knots.size(), sc.model.n_particles() + 8);
  EXPECT_EQ(d.knots.front().color, Eigen::Vector3f(sc.view.frame_color.cast<float>()));
  // Each capsule is a cylinder; then the ball.
  EXPECT_EQ(d.meshes.size(), sc.model.capsules.size() + 1);
  EXPECT_EQ(d.meshes.back().material.texture, Texture::kBall);
  EXPECT_TRUE(d.meshes.back().own_shadow_rect);
  // The shadow bounds hold the net and the ball.
  EXPECT_LE(d.bounds_min.y(), -1.0f);
  EXPECT_GE(d.bounds_max.x(), static_cast<float>(s.bx(0, 0)));

  ViewSpec shear_only = sc.view;
  shear_only.draw_springs = {false, true, false};
  shear_only.draw_knots = false;
  const DrawList e = make_draw_list(sc.model, s, shear_only);
  EXPECT_EQ(e.segments.size(), sc.model.springs[1].size());
  EXPECT_EQ(e.knots.size(), 8u);  // the frame's joints only
}

TEST(View, TheCameraIsTheScenes) {
  const Scene sc = load_scene(kBasket, {"camera.eye_m=[1, 2, 3]", "camera.fov_deg=30"});
  const DrawList d = make_draw_list(sc.model, initial_state(sc.model), sc.view);
  EXPECT_EQ(d.camera.eye, Eigen::Vector3f(1, 2, 3));
  EXPECT_EQ(d.camera.fov_deg, 30.0f);
  // The reference eye (8, 6, 8) by default, looking at the net's origin.
  const DrawList def = make_draw_list(sc.model, initial_state(sc.model), load_scene(kBasket).view);
  EXPECT_EQ(def.camera.eye, Eigen::Vector3f(8, 6, 8));
  EXPECT_EQ(def.camera.target, Eigen::Vector3f(2, 1, 2));
}

}  // namespace
}  // namespace swish::render
