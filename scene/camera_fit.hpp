#pragma once
// The default camera: when the scene gives no camera.eye_m, the eye is put
// where the net, the frame and the balls' flights (from the throws) fill the
// view from a named direction, with a margin, for the frame's aspect.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "engine/contacts/obstacle.hpp"
#include "engine/model.hpp"
#include "scene/scene_loader.hpp"

namespace swish {

// The named views' directions, from the target towards the eye (unit):
// three_quarter from +x +z and 30 degrees above, front from +z and side from
// +x 14 degrees above, top straight down (framed_view turns it so that the
// scene's longer side runs across the frame).
const std::vector<std::string>& camera_view_names();
Eigen::Vector3d camera_view_direction(const std::string& name);

// The points a default camera keeps in view: the net at rest, the frame's
// capsules, and each throw's free flight (gravity alone) from its start until
// it falls below the net's top inside the net's span, lands or `duration_s`
// ends, where it comes within a net half-diagonal of the net's centre
// (a throw from afar enters from the frame's edge); the balls' and
// capsules' radii around them.
Eigen::Matrix3Xd framing_points(const Model& model, double duration_s);

struct FittedCamera {
  Eigen::Vector3d eye, target;
};

// The eye along `direction` from the target at which every point lies
// inside the view (vertical field of view `fov_deg`, width / height
// `aspect`) with `margin` of the frame's half-size to spare on the tightest
// side; the target is the view's centre of the points unless `fixed_target`
// gives it.
FittedCamera fit_camera(const Eigen::Matrix3Xd& points, const Eigen::Vector3d& direction, double fov_deg, double aspect,
                        double margin = 0.1, const std::optional<Eigen::Vector3d>& fixed_target = std::nullopt);

// The direction a fitted view looks from: camera_view's, turned round as
// view_turned says.
Eigen::Vector3d view_direction(const ViewSpec& view);

// Chooses view.view_turned for `obstacles` (view_direction then takes it):
// the first of camera_view's direction and its turns in x, z, and both
// whose fitted eye (for `aspect`) sees the target and the framing's middle.
void turn_from_obstacles(ViewSpec& view, const std::vector<Obstacle>& obstacles, double aspect);

// `view` for a frame of width / height `aspect`: its fitted parts refitted
// (the fit keeps the scene in view whatever the frame's shape); a view whose
// eye the scene gives is returned as it is.
ViewSpec framed_view(const ViewSpec& view, double aspect);

}  // namespace swish
