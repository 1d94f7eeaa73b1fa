#include "scene/camera_fit.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace swish {

const std::vector<std::string>& camera_view_names() {
  static const std::vector<std::string> names = {"three_quarter", "front", "side", "top"};
  return names;
}

Eigen::Vector3d camera_view_direction(const std::string& name) {
  if (name == "three_quarter") return Eigen::Vector3d(1.0, 0.8, 1.0).normalized();
  if (name == "front") return Eigen::Vector3d(0.0, 0.25, 1.0).normalized();
  if (name == "side") return Eigen::Vector3d(1.0, 0.25, 0.0).normalized();
  if (name == "top") return Eigen::Vector3d(0.0, 1.0, 0.0);
  throw std::invalid_argument("no camera view " + name);
}

namespace {
// A ball's or a bar's extent: its centre and six points a radius away.
void add_sphere(std::vector<Eigen::Vector3d>& out, const Eigen::Vector3d& c, double r) {
  out.push_back(c);
  for (int a = 0; a < 3; ++a)
    for (const double s : {-r, r}) {
      Eigen::Vector3d p = c;
      p[a] += s;
      out.push_back(p);
    }
}
}  // namespace

Eigen::Matrix3Xd framing_points(const Model& m, double duration_s) {
  std::vector<Eigen::Vector3d> pts;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for (Eigen::Index k = 0; k < m.rest_position_m.cols(); ++k) {
    pts.emplace_back(m.rest_position_m.col(k));
    lo = lo.cwiseMin(m.rest_position_m.col(k));
    hi = hi.cwiseMax(m.rest_position_m.col(k));
  }
  for (const Capsule& c : m.capsules) {
    add_sphere(pts, c.a, c.radius_m);
    add_sphere(pts, c.b, c.radius_m);
  }
  const bool has_net = m.rest_position_m.cols() > 0;
  // A ball's flight counts where it comes near: within the net's
  // half-diagonal of its centre (at least 1 m); a throw from afar enters
  // the frame from its edge instead of shrinking the net to a speck.
  const Eigen::Vector3d centre = has_net ? Eigen::Vector3d(0.5 * (lo + hi)) : Eigen::Vector3d::Zero();
  const double near = has_net ? std::max(1.0, 0.5 * (hi - lo).norm()) : 1e300;
  constexpr double kStep = 0.02;
  for (const Throw& t : m.throws) {
    const double span = std::max(0.0, duration_s - t.time_s);
    for (double s = 0.0; s <= span; s += kStep) {
      const Eigen::Vector3d p = t.position_m + t.velocity_m_s * s + 0.5 * m.gravity_m_s2 * s * s;
      if ((p - centre).norm() <= near) add_sphere(pts, p, t.radius_m);
      const bool falling = (t.velocity_m_s + m.gravity_m_s2 * s).dot(m.gravity_m_s2) > 0.0;
      const bool over_net = has_net && p.x() >= lo.x() && p.x() <= hi.x() && p.z() >= lo.z() && p.z() <= hi.z();
      if ((falling && over_net && p.y() <= hi.y()) || p.y() - t.radius_m <= m.ground_y_m) break;
    }
  }
  Eigen::Matrix3Xd out(3, static_cast<Eigen::Index>(pts.size()));
  for (std::size_t k = 0; k < pts.size(); ++k) out.col(static_cast<Eigen::Index>(k)) = pts[k];
  return out;
}

namespace {
// The camera's axes for an eye along `d` from its target, as render's look_at
// makes them: right, up (y, or z when looking along y).
void camera_axes(const Eigen::Vector3d& d, Eigen::Vector3d& right, Eigen::Vector3d& up) {
  const Eigen::Vector3d forward = -d;
  Eigen::Vector3d world_up(0.0, 1.0, 0.0);
  if (forward.cross(world_up).norm() < 1e-6) world_up = Eigen::Vector3d(0.0, 0.0, 1.0);
  right = forward.cross(world_up).normalized();
  up = right.cross(forward);
}
}  // namespace

FittedCamera fit_camera(const Eigen::Matrix3Xd& points, const Eigen::Vector3d& direction, double fov_deg, double aspect,
                        double margin, const std::optional<Eigen::Vector3d>& fixed_target) {
  const Eigen::Vector3d d = direction.normalized();
  Eigen::Vector3d right, up;
  camera_axes(d, right, up);
  const double ty = std::tan(fov_deg * M_PI / 360.0) * (1.0 - margin), tx = ty * aspect;
  Eigen::Vector3d c = fixed_target.value_or(
      points.cols() > 0 ? Eigen::Vector3d(0.5 * (points.rowwise().minCoeff() + points.rowwise().maxCoeff()))
                        : Eigen::Vector3d::Zero());
  double dist = 1.0;
  // The distance that fits every point about c; then c moved to the middle
  // of the points' projection (the nearer side looks larger), and again.
  for (int round = 0; round < 8; ++round) {
    dist = 0.5;
    for (Eigen::Index k = 0; k < points.cols(); ++k) {
      const Eigen::Vector3d q = points.col(k) - c;
      const double w = q.dot(d);
      dist = std::max({dist, w + std::abs(q.dot(right)) / tx, w + std::abs(q.dot(up)) / ty});
    }
    if (fixed_target || round == 7 || points.cols() == 0) break;
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
    for (Eigen::Index k = 0; k < points.cols(); ++k) {
      const Eigen::Vector3d q = points.col(k) - c;
      const double z = dist - q.dot(d);
      x0 = std::min(x0, q.dot(right) / z), x1 = std::max(x1, q.dot(right) / z);
      y0 = std::min(y0, q.dot(up) / z), y1 = std::max(y1, q.dot(up) / z);
    }
    c += right * (0.5 * (x0 + x1) * dist) + up * (0.5 * (y0 + y1) * dist);
  }
  return {c + d * dist, c};
}

Eigen::Vector3d view_direction(const ViewSpec& view) {
  Eigen::Vector3d d = camera_view_direction(view.camera_view);
  if (view.view_turned.find('x') != std::string::npos) d.x() = -d.x();
  if (view.view_turned.find('z') != std::string::npos) d.z() = -d.z();
  return d;
}

namespace {

// Whether an obstacle stands on the line from a to b: a point of it, taken
// every kSightStep, within half that of a surface or inside a solid. The
// last kSightEnd before b does not count: what the eye looks at may lie on
// an obstacle (a net hung over a box).
constexpr double kSightStep = 0.02, kSightEnd = 0.1;
bool blocked(const std::vector<Obstacle>& obstacles, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const double length = (b - a).norm() - kSightEnd;
  if (!(length > 0.0)) return false;
  const Eigen::Vector3d along = (b - a).normalized();
  const int n = static_cast<int>(std::ceil(length / kSightStep));
  for (const Obstacle& o : obstacles)
    for (int k = 0; k <= n; ++k) {
      SurfacePoint sp;
      const Eigen::Vector3d p = a + along * (length * k / n);
      if (nearest_surface(o, p, 0.5 * kSightStep, &sp) && sp.distance < 0.5 * kSightStep) return true;
    }
  return false;
}

}  // namespace

void turn_from_obstacles(ViewSpec& view, const std::vector<Obstacle>& obstacles, double aspect) {
  view.view_turned.clear();
  if (!view.fit_eye || obstacles.empty() || view.framing.cols() == 0) return;
  const Eigen::Vector3d middle = 0.5 * (view.framing.rowwise().minCoeff() + view.framing.rowwise().maxCoeff());
  for (const char* turn : {"", "x", "z", "x and z"}) {
    ViewSpec v = view;
    v.view_turned = turn;
    const Eigen::Vector3d d = view_direction(v), named = camera_view_direction(v.camera_view);
    // A turn that changes nothing (front has no x to turn) is not tried.
    if (*turn != '\0' && (d - named).norm() < 1e-12) continue;
    const ViewSpec fitted = framed_view(v, aspect);
    if (!blocked(obstacles, fitted.eye_m, fitted.target_m) && !blocked(obstacles, fitted.eye_m, middle)) {
      view.view_turned = turn;
      return;
    }
  }
}

ViewSpec framed_view(const ViewSpec& view, double aspect) {
  if (!view.fit_eye) return view;
  ViewSpec v = view;
  Eigen::Vector3d direction = view_direction(v);
  if (v.camera_view == "top" && v.framing.cols() > 0) {
    // Straight down, the frame's width along the scene's longer side: tilted
    // 1 degree off the shorter one, so that the camera's up is the world's
    // +y projected (render's look_at) and its right the longer side.
    const Eigen::Vector3d span = v.framing.rowwise().maxCoeff() - v.framing.rowwise().minCoeff();
    direction += span.x() >= span.z() ? Eigen::Vector3d(0.0, 0.0, 0.0175) : Eigen::Vector3d(0.0175, 0.0, 0.0);
    direction.normalize();
  }
  const FittedCamera c = fit_camera(v.framing, direction, v.fov_deg, aspect, 0.1,
                                    v.fit_target ? std::nullopt : std::optional<Eigen::Vector3d>(v.target_m));
  v.eye_m = c.eye;
  v.target_m = c.target;
  return v;
}

}  // namespace swish
