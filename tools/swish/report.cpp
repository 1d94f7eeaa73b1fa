#include "tools/swish/report.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "engine/integrators/local_global.hpp"
#include "engine/simulation.hpp"

namespace swish::cli {

std::string num(double v, int digits) {
  if (std::isinf(v)) return "any";
  std::ostringstream o;
  o << std::setprecision(digits) << v;
  return o.str();
}

namespace {

// The assets the scene names (by key), and where swish's own came from.
void print_assets(std::ostream& out, const SceneAssets& a) {
  out << std::left << std::setw(12) << "assets";
  std::string own, sep;
  for (const AssetRef* r : {&a.ball_mesh, &a.ball_texture, &a.frame_mesh, &a.ground_texture}) {
    if (r->key.empty()) {
      own = r->data;
      continue;
    }
    out << sep << r->key << " = " << r->path;
    sep = "; ";
  }
  if (!own.empty()) out << sep << (sep.empty() ? "swish's own" : "the rest swish's own") << ", data folder " << own;
  out << "\n";
}

// The camera a frame is drawn from, and where it came from.
void print_camera(std::ostream& out, const ViewSpec& v) {
  auto vec = [](const Eigen::Vector3d& x) { return "(" + num(x.x()) + ", " + num(x.y()) + ", " + num(x.z()) + ")"; };
  out << std::left << std::setw(12) << "camera"
      << "eye " << vec(v.eye_m) << " m, target " << vec(v.target_m) << " m, fov " << num(v.fov_deg) << " degrees: "
      << (v.fit_eye
              ? "fitted from " + v.camera_view +
                    (v.view_turned.empty() ? ""
                                           : " turned round in " + v.view_turned + " (an obstacle was in the way)") +
                    " to the net, the frame and the throws' flights" +
                    (v.fit_target ? "" : " about the scene's target") + " (for 16:9; refitted to the frame's aspect)"
              : std::string("the scene's eye_m"))
      << "\n";
}

// "box, 10 x 15 x 10 knots, origin_m (...) (...)": the net's shape in a line.
std::string net_text(const NetSpec& n, auto vec) {
  const std::string at = ", origin_m " + vec(n.origin_m);
  switch (n.shape) {
    case NetShape::kBox:
      return "box, " + std::to_string(n.points[0]) + " x " + std::to_string(n.points[1]) + " x " +
             std::to_string(n.points[2]) + " knots" + at + " (grid point nx/2, ny/2, nz/2)";
    case NetShape::kFlat:
      return "flat, " + std::to_string(n.points[0]) + " x " + std::to_string(n.points[2]) + " knots" + at +
             " (its centre)";
    case NetShape::kCylinder:
      return "cylinder, " + std::to_string(n.points[0]) + " knots around in " + std::to_string(n.points[1]) +
             " rings, radius " + num(n.radius_m) + " m at the top, " + num(n.bottom_radius_m) + " m at the bottom " +
             num(n.length_m) + " m below" + (n.closed_bottom ? ", closed" : "") + at + " (the top ring's centre)";
    case NetShape::kDisc:
      return "disc, radius " + num(n.radius_m) + " m, " +
             (n.disc_layout == DiscLayout::kRings
                  ? std::to_string(n.points[0]) + " rings of " + std::to_string(n.points[1]) + " knots"
                  : "a grid of " + std::to_string(n.points[0]) + " knots across") +
             at + " (its centre)";
    case NetShape::kMesh:
      return "mesh " + n.mesh_file + ", " + std::to_string(n.mesh.x.cols()) + " knots, " +
             std::to_string(n.mesh.faces.size()) + " faces, centred at " + vec(n.origin_m);
  }
  return "";
}

// The net's rows: its shape, a mesh's spring rule, its bounds, its pins.
void print_net(std::ostream& out, const Scene& scene) {
  const Model& m = scene.model;
  auto row = [&](const std::string& k) -> std::ostream& { return out << std::left << std::setw(12) << k; };
  auto vec = [](const Eigen::Vector3d& v) { return "(" + num(v.x()) + ", " + num(v.y()) + ", " + num(v.z()) + ")"; };
  row("net") << net_text(scene.net, vec) << ", " << m.capsules.size() << " frame capsules\n";
  if (!scene.weave_rule.empty()) row("") << "springs from " << scene.weave_rule << "\n";
  if (m.rest_position_m.cols() > 0) {
    const Eigen::Vector3d lo = m.rest_position_m.rowwise().minCoeff(), hi = m.rest_position_m.rowwise().maxCoeff();
    row("") << "bounds x " << num(lo.x()) << " to " << num(hi.x()) << ", y " << num(lo.y()) << " to " << num(hi.y())
            << ", z " << num(lo.z()) << " to " << num(hi.z()) << " m (at rest)\n";
  }
  if (!scene.pin_counts.empty()) {
    row("pins");
    for (std::size_t p = 0; p < scene.pin_counts.size(); ++p)
      out << (p ? ", " : "") << scene.pin_counts[p].first << " " << scene.pin_counts[p].second;
    out << " (knots each took)\n";
  }
}

// The colliders' row: the ground, the frame, the obstacles.
void print_colliders(std::ostream& out, const Model& m) {
  out << std::left << std::setw(12) << "colliders";
  out << "ground plane y = " << num(m.ground_y_m) << " m";
  if (!m.capsules.empty())
    out << "; frame of " << m.capsules.size() << " capsules, radius " << num(m.capsules[0].radius_m) << " m";
  if (!m.obstacles.empty()) {
    static const char* const kShape[] = {"plane", "box", "sphere", "capsule", "mesh"};
    out << "; obstacles:";
    for (std::size_t k = 0; k < m.obstacles.size(); ++k) {
      const Obstacle& o = m.obstacles[k];
      out << (k ? ", " : " ") << kShape[static_cast<int>(o.shape)];
      if (o.shape == Obstacle::Shape::kMesh && o.mesh)
        out << " of " << o.mesh->triangles().size() << " triangles ("
            << (o.mesh->closed() ? "closed: a solid" : "open: a surface") << ")";
    }
  }
  out << "\n";
}

}  // namespace

void print_knots(std::ostream& out, const Scene& scene) {
  const Model& m = scene.model;
  std::vector<std::string> sets(m.n_particles());
  for (const auto& [name, knots] : build_net(scene.net).sets)
    for (std::int32_t k : knots)
      sets[static_cast<std::size_t>(k)] += (sets[static_cast<std::size_t>(k)].empty() ? "" : " ") + name;
  out << "knot,x_m,y_m,z_m,pinned,sets\n";
  std::ostringstream o;
  o.precision(9);
  for (Eigen::Index k = 0; k < m.rest_position_m.cols(); ++k)
    o << k << "," << m.rest_position_m(0, k) << "," << m.rest_position_m(1, k) << "," << m.rest_position_m(2, k) << ","
      << (m.pinned[static_cast<std::size_t>(k)] ? 1 : 0) << "," << sets[static_cast<std::size_t>(k)] << "\n";
  out << o.str();
}

void print_model(std::ostream& out, const Scene& scene, const StabilityEstimate& est) {
  const Model& m = scene.model;
  auto row = [&](const std::string& k) -> std::ostream& { return out << std::left << std::setw(12) << k; };
  row("scene") << scene.path << "\n";
  const std::size_t np = m.n_particles(), pinned = m.n_pinned();
  double total_mass = 0.0;
  for (Eigen::Index p = 0; p < m.mass_kg.size(); ++p) total_mass += m.mass_kg[p];
  print_net(out, scene);
  print_camera(out, scene.view);
  row("particles") << np << " (" << pinned << " pinned, " << np - pinned << " free), " << num(total_mass)
                   << " kg in all, lightest " << num(m.mass_kg.size() ? m.mass_kg.minCoeff() : 0.0) << " kg\n";
  row("springs") << m.n_springs() << " in all\n";
  for (int k = 0; k < kSpringKinds; ++k) {
    const SpringSet& s = m.springs[k];
    row("") << "  " << std::setw(11) << spring_kind_name(static_cast<SpringKind>(k)) << std::right << std::setw(6)
            << s.size() << std::left;
    if (s.size())
      out << "  ks " << num(s.stiffness_n_m) << " N/m, kd " << num(s.damper_n_s_m) << " N s/m";
    else
      out << "  (none)";
    out << "\n";
  }
  row("balls") << m.throws.size() << " thrown";
  for (std::size_t b = 0; b < m.throws.size() && b < 6; ++b)
    out << (b ? ", " : ": ") << "t " << num(m.throws[b].time_s) << " s";
  if (m.throws.size() > 6) out << ", ...";
  out << "\n";
  for (std::size_t k = 0; k < scene.shot_notes.size() && k < 8; ++k) row("") << scene.shot_notes[k] << "\n";
  print_colliders(out, m);
  print_assets(out, scene.assets);
  // Each list grouped by why: named by the scene, by --set, or a default.
  auto effects = [&](bool state) {
    std::vector<std::pair<std::string, std::string>> groups;  // why -> names
    for (int e = 0; e < kEffectCount; ++e) {
      if (m.on[e] != state) continue;
      const std::string& why = scene.effect_why[e];
      auto g = std::find_if(groups.begin(), groups.end(), [&](const auto& x) { return x.first == why; });
      if (g == groups.end()) g = groups.insert(groups.end(), {why, ""});
      g->second += (g->second.empty() ? "" : " ") + std::string(effect_name(static_cast<Effect>(e)));
    }
    std::string text;
    for (const auto& [why, names] : groups)
      text += (text.empty() ? "" : "; ") + names + (why.empty() ? "" : " (" + why + ")");
    return text.empty() ? std::string("(none)") : text;
  };
  row("effects on") << effects(true) << "\n";
  row("effects off") << effects(false) << "\n";
  row("integrator") << integrator_name(m.integrator) << ", dt " << num(m.dt_s) << " s, " << num(scene.duration_s)
                    << " s by default\n";
  row("stable dt") << "from the stiffest mode (at rest, and over the probe run unless --probe 0): omega "
                   << num(std::sqrt(est.omega2_max)) << " rad/s, damping " << num(est.gamma_max) << " 1/s (ks "
                   << num(est.max_stiffness_n_m) << " N/m, kd " << num(est.max_damper_n_s_m)
                   << " N s/m, lightest particle " << num(est.min_mass_kg) << " kg)"
                   << (est.gamma_top > 0.0 ? "; the dampers' fastest mode " + num(est.gamma_top) + " 1/s at omega " +
                                                 num(std::sqrt(std::max(0.0, est.omega2_at_gamma_top))) + " rad/s"
                                           : std::string())
                   << "\n";
  for (int i = 0; i < kIntegratorCount; ++i) {
    const double d = est.max_dt_s[i];
    row("") << "  " << std::setw(18) << integrator_name(static_cast<Integrator>(i))
            << (d == 0.0 ? std::string("unstable at any dt") : (std::isinf(d) ? "any dt" : "dt <= " + num(d, 3) + " s"))
            << (static_cast<Integrator>(i) == m.integrator ? "   <- this scene" : "") << "\n";
  }
}

namespace {

// The converged reference of the settle probe at most: with Chebyshev, this
// many iterations are past what a user sees (the peer net at 1/60 s, whose plain
// rate is 0.9977: its centre knot within 0.2 mm of 400 iterations' path,
// where 30 iterations stray 2.3 mm).
constexpr int kReferenceIterations = 100;
// The settle probe: at most this long and this many steps.
constexpr double kSettleSeconds = 1.0;
constexpr double kSettleSteps = 200.0;

// Steps the net alone from rest under the scene's iterations and under the
// reference, side by side, and keeps the largest gap and motion.
void settle_probe(const Model& scene_model, LocalGlobalReport& r) {
  Model a = scene_model;
  a.throws.clear();
  a.monitor.enabled = false;  // a gap is what is measured; the run itself is check's business
  Model b = a;
  // Enough plain iterations to leave a thousandth of a step's error, at most
  // the reference's count (with Chebyshev, which converges faster still).
  const int enough =
      r.rho > 0.0 && r.rho < 1.0 ? static_cast<int>(std::ceil(std::log(1e-3) / std::log(r.rho))) : kReferenceIterations;
  b.lg_iterations = std::max(a.lg_iterations + 1, std::min(kReferenceIterations, enough));
  b.lg_chebyshev = true;
  r.reference_iterations = b.lg_iterations;
  const auto steps = static_cast<int>(std::min(kSettleSteps, std::ceil(kSettleSeconds / a.dt_s)));
  r.settle_s = steps * a.dt_s;
  State sa = initial_state(a), sb = initial_state(b);
  const Eigen::Matrix3Xd x0 = sb.x;
  Simulation run_a(a, sa), run_b(b, sb);
  for (int k = 0; k < steps; ++k) {
    run_a.step(sa);
    run_b.step(sb);
    r.gap_m = std::max(r.gap_m, (sa.x - sb.x).colwise().norm().maxCoeff());
    r.motion_m = std::max(r.motion_m, (sb.x - x0).colwise().norm().maxCoeff());
  }
}

}  // namespace

LocalGlobalReport local_global_report(const Model& m) {
  LocalGlobalReport r;
  if (m.integrator != Integrator::kLocalGlobal) return r;
  r.applies = true;
  r.rho = local_global_rate(m, m.dt_s);
  r.left = std::pow(r.rho, m.lg_iterations);
  r.needed = iterations_to_converge(r.rho);
  // Iterations that leave a thousandth of each step's error or less need no probe.
  if (m.n_particles() > 0 && r.left > 1e-3) settle_probe(m, r);
  return r;
}

void print_local_global(std::ostream& out, const Model& m, const LocalGlobalReport& r) {
  if (!r.applies) return;
  const std::string how = m.lg_anderson > 0 ? " (Anderson, window " + std::to_string(m.lg_anderson) + ")"
                          : m.lg_chebyshev  ? " (Chebyshev in steps without a ball on the net)"
                                            : "";
  out << std::left << std::setw(12) << "iterations" << (m.lg_tolerance_m > 0.0 ? "at most " : "") << m.lg_iterations
      << " a step" << how
      << (m.lg_tolerance_m > 0.0
              ? ", stopping within " + num(1000.0 * m.lg_tolerance_m, 3) + " mm of the step's solution"
              : "")
      << "; each plain one shrinks a step's error by " << num(r.rho, 4) << " here (measured at rest, dt " << num(m.dt_s)
      << " s): " << m.lg_iterations << " leave " << num(100.0 * r.left, 3) << "% of it, " << r.needed
      << " would leave 10%\n";
  if (r.settle_s > 0.0)
    out << std::setw(12) << ""
        << "the net settling from rest, " << num(r.settle_s, 3) << " s without balls: knots "
        << num(1000.0 * r.gap_m, 3) << " mm at most from a converged solve's path (" << r.reference_iterations
        << " iterations), against " << num(1000.0 * r.motion_m, 3) << " mm of motion\n";
}

std::string local_global_warning(const Model& m, const LocalGlobalReport& r) {
  if (!r.applies || !(r.gap_m > 0.1 * r.motion_m)) return "";
  std::ostringstream o;
  o << "warning: local_global's " << m.lg_iterations << " iterations at dt " << num(m.dt_s)
    << " s are too few to converge: settling from rest, the net strays up to " << num(1000.0 * r.gap_m, 3)
    << " mm from a converged solve's path, " << num(100.0 * r.gap_m / r.motion_m, 3) << "% of its "
    << num(1000.0 * r.motion_m, 3)
    << " mm of motion (it moves as if stiffer across its strings and softer along them); raise "
       "simulation.iterations or lower simulation.dt_s (swish accuracy measures what the iterations cost and buy)";
  return o.str();
}

std::string stability_warning(const Model& m, const StabilityEstimate& est) {
  const double limit = est.max_dt_s[static_cast<int>(m.integrator)];
  if (limit >= m.dt_s) return "";
  std::ostringstream o;
  o << "warning: dt " << num(m.dt_s) << " s exceeds " << integrator_name(m.integrator) << "'s estimated stable step ";
  if (limit == 0.0)
    o << "(it is unstable at any dt here: nothing damps its growth)";
  else
    o << num(limit, 3) << " s";
  o << "; expect the stability monitor to stop the run";
  return o.str();
}

}  // namespace swish::cli
