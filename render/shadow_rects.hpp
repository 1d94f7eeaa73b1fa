#pragma once
// Where on the screen shadows can fall: the ground is drawn a second time,
// with its shadows, only inside these rectangles (the rest of the ground is
// the cached sunlit background). One rectangle for the net and the frame,
// one for each mesh that moves apart from them (a ball): one rectangle round
// them all grew to a third of the screen while a ball flew.

#include <Eigen/Core>
#include <vector>

#include "render/draw_list.hpp"

namespace swish::render {

// Pixels, origin at the bottom left (GL's window coordinates).
struct ScreenRect {
  int x = 0, y = 0, width = 0, height = 0;
  bool operator==(const ScreenRect&) const = default;
};

// The rectangle holding every point of the ground (at height ground_y) that
// a caster inside the box can shade: the box's corners and their shadows
// along `light` (normalised, towards the sun), seen through view_proj, plus
// two pixels of margin, clamped to the frame. The whole frame when the sun
// is within 3 degrees of the horizon (shadows run off to it) or a point is
// behind the camera.
ScreenRect shadow_rect(float ground_y, const Eigen::Vector3f& box_min, const Eigen::Vector3f& box_max,
                       const Eigen::Vector3f& light, const Eigen::Matrix4f& view_proj, int width, int height);

// The rectangles of a frame: each mesh marked own_shadow_rect gets one, and
// the strings, knots and other meshes share one (when there are any).
std::vector<ScreenRect> shadow_rects(const DrawList& list, const Eigen::Vector3f& light,
                                     const Eigen::Matrix4f& view_proj, int width, int height);

}  // namespace swish::render
