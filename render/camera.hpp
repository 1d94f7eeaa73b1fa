#pragma once
// The transforms a frame is drawn with, as CPU code: the camera's view and
// projection (OpenGL's conventions: the eye looks down -z, depth maps to
// [-1, 1]) and the sun's orthographic view of the shadow casters.

#include <Eigen/Core>

#include "render/draw_list.hpp"

namespace swish::render {

// World to eye: `eye` to the origin, `target` onto -z, `up` into the y-z
// half-plane with y > 0 (when `up` is along the view, z is used instead).
Eigen::Matrix4f look_at(const Eigen::Vector3f& eye, const Eigen::Vector3f& target, const Eigen::Vector3f& up);

// Eye to clip: vertical field of view in degrees, width / height, and the
// near and far planes' distances.
Eigen::Matrix4f perspective(float fov_deg, float aspect, float near, float far);

// Eye to clip for a cube of half-width `half` (x, y) between near and far.
Eigen::Matrix4f ortho(float half, float near, float far);

// The camera's world-to-clip transform for a frame of this aspect (near
// 5 cm, far 400 m).
Eigen::Matrix4f camera_view_proj(const Camera& camera, float aspect);

// The sun's world-to-clip transform: the sphere around the box (at least
// 0.5 m in radius) seen from along `light` (normalised), filling the clip
// cube.
Eigen::Matrix4f light_view_proj(const Eigen::Vector3f& bounds_min, const Eigen::Vector3f& bounds_max,
                                const Eigen::Vector3f& light);

}  // namespace swish::render
