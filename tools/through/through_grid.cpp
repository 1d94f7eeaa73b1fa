#include "tools/through/through_grid.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "engine/contacts/net_passage.hpp"
#include "engine/geometry.hpp"
#include "engine/monitor.hpp"
#include "engine/simulation.hpp"
#include "engine/stable_step.hpp"
#include "scene/scene_loader.hpp"

namespace swish::through {

namespace {

std::string num(double v) {
  std::ostringstream o;
  o.precision(17);
  o << v;
  return o.str();
}

std::string vec(double x, double y, double z) { return "[" + num(x) + "," + num(y) + "," + num(z) + "]"; }

const char* aim_name(Aim a) { return a == Aim::kKnot ? "knot" : a == Aim::kString ? "string" : "cell"; }

}  // namespace

std::vector<std::string> overrides(const Case& c) {
  std::vector<std::string> o = {std::string("simulation.integrator=") + integrator_name(c.integrator),
                                "simulation.dt_s=" + num(c.dt_s), "net.particle_mass_kg=" + num(c.knot_mass_kg)};
  if (c.knot_mass_kg < 0.05) {
    // The light net: stiffer strings and dampers scaled with the mass.
    o.push_back("net.structural.stiffness_n_m=4000");
    o.push_back("net.structural.damper_n_s_m=40");
  }
  double mass = 1.0, duration = c.speed_m_s <= 10.0 ? 1.0 : 0.5;
  // The point aimed at on the net (y = 1): knot 112, the middle of the string
  // from it towards +x, or the centre of the cell beyond.
  const Aim at = c.motion == Motion::kUpdraft ? c.rest_on : c.aim;
  const double ax = at == Aim::kKnot ? 0.0 : 0.1, az = at == Aim::kCell ? 0.1 : 0.0;
  double px = ax, py = 1.0, pz = az, vx = 0.0, vy = 0.0;
  if (c.motion == Motion::kThrown || c.motion == Motion::kHeavyLanding) {
    const double a = c.angle_deg * M_PI / 180.0, sx = std::sin(a), sy = -std::cos(a);
    // Starts far enough back to reach the net in about 10 ms (at least 5 cm off).
    const double back = c.radius_m + std::max(0.05, 0.01 * c.speed_m_s);
    px -= sx * back;
    py -= sy * back;
    vx = c.speed_m_s * sx;
    vy = c.speed_m_s * sy;
    if (c.motion == Motion::kHeavyLanding) mass = 50.0;
  } else {
    mass = 5.0;
    py += c.radius_m;
    o.push_back("effects.wind=true");
    o.push_back("world.wind_m_s=[0,60,0]");
    o.push_back("world.wind_drag_n_s_m=" + num(c.wind_drag_n_s_m));
  }
  o.push_back("simulation.duration_s=" + num(duration));
  o.push_back("throws=[{time_s=0.0,position_m=" + vec(px, py, pz) + ",velocity_m_s=" + vec(vx, vy, 0.0) +
              ",radius_m=" + num(c.radius_m) + ",mass_kg=" + num(mass) + "}]");
  return o;
}

double signed_distance(const Model& m, const State& s, Eigen::Index ball) {
  // Which side: the parity of the cells a ray straight up from the centre
  // crosses (the net is a sheet pinned round its top; from under it the ray
  // crosses it an odd number of times, from over it or from inside a pocket
  // pressed into it an even number), the ray moved off by less than a
  // micrometre so that it meets no edge or knot exactly. How far: to the
  // nearest point of the surface.
  const Eigen::Vector3d c = s.bx.col(ball);
  const double ox = c.x() + 1.2345e-7, oz = c.z() + 2.3456e-7;
  int crossings = 0;
  double nearest = std::numeric_limits<double>::infinity();
  for (const auto& t : m.surface) {
    const Eigen::Vector3d a = s.x.col(t[0]), b = s.x.col(t[1]), e = s.x.col(t[2]);
    const Eigen::Vector3d w = closest_on_triangle(a, b, e, c);
    nearest = std::min(nearest, (w[0] * a + w[1] * b + w[2] * e - c).norm());
    const double det = (b.x() - a.x()) * (e.z() - a.z()) - (e.x() - a.x()) * (b.z() - a.z());
    if (det == 0.0) continue;
    const double u = ((ox - a.x()) * (e.z() - a.z()) - (e.x() - a.x()) * (oz - a.z())) / det;
    const double v = ((b.x() - a.x()) * (oz - a.z()) - (ox - a.x()) * (b.z() - a.z())) / det;
    if (u < 0.0 || v < 0.0 || u + v > 1.0) continue;
    if (a.y() + u * (b.y() - a.y()) + v * (e.y() - a.y()) > c.y()) ++crossings;
  }
  return crossings % 2 == 0 ? nearest : -nearest;
}

Result run(const std::string& flatnet_path, const Case& c) { return run_scene(flatnet_path, overrides(c), c.radius_m); }

Result run_scene(const std::string& path, const std::vector<std::string>& overrides, double radius_m,
                 bool skip_unstable) {
  Result r;
  const Scene sc = load_scene(path, overrides);
  const Model& m = sc.model;
  if (skip_unstable && m.integrator != Integrator::kImplicitEuler &&
      estimate_stability(m).max_dt_s[static_cast<int>(m.integrator)] < m.dt_s) {
    r.skipped = true;
    return r;
  }
  State s = initial_state(m);
  Simulation sim(m, s);
  PassageWatch watch(m);
  watch.look(s);
  // The side the ball starts on, once it is near the net (a thrown ball
  // starts a little way off it; the updraft's rests on it).
  double side = 0.0;
  try {
    while (s.t_s < sc.duration_s - 0.5 * m.dt_s) {
      sim.step(s);
      if (s.bx.cols() > 0) {
        const double d = signed_distance(m, s, 0);
        if (side == 0.0 && std::abs(d) > 0.5 * radius_m) side = d > 0.0 ? 1.0 : -1.0;
        if (side * d < -r.deepest_m) {
          r.deepest_m = -side * d;
          r.deepest_t_s = s.t_s;
        }
      }
      if (!watch.look(s).empty()) {
        r.through = true;
        r.through_t_s = s.t_s;
        break;
      }
    }
  } catch (const InstabilityError& e) {
    r.diagnosed = true;
    r.message = e.what();
  }
  return r;
}

std::string describe(const Case& c) {
  std::ostringstream o;
  o << integrator_name(c.integrator) << " dt " << c.dt_s << " s, ";
  if (c.motion == Motion::kUpdraft)
    o << "5 kg ball r " << c.radius_m << " m resting on a " << aim_name(c.rest_on) << ", net blown up at 60 m/s (drag "
      << c.wind_drag_n_s_m << " N s/m)";
  else
    o << (c.motion == Motion::kHeavyLanding ? "50 kg" : "1 kg") << " ball r " << c.radius_m << " m at " << c.speed_m_s
      << " m/s, " << c.angle_deg << " deg, at a " << aim_name(c.aim);
  o << ", knots " << c.knot_mass_kg << " kg";
  return o.str();
}

std::vector<double> steps() { return {0.001, 0.004, 0.01, 1.0 / 60.0}; }

std::vector<Case> grid(int every) {
  std::vector<Case> throws;
  for (double mass : {0.2, 0.1, 0.02})
    for (double r : {0.02, 0.05, 0.1, 0.3})
      for (double v : {1.0, 10.0, 50.0, 200.0})
        for (int angle : {0, 45})
          for (Aim aim : {Aim::kKnot, Aim::kString, Aim::kCell}) {
            Case c;
            c.radius_m = r;
            c.speed_m_s = v;
            c.angle_deg = angle;
            c.aim = aim;
            c.knot_mass_kg = mass;
            throws.push_back(c);
          }
  std::vector<Case> moving;
  for (double r : {0.05, 0.1, 0.3}) {
    for (double drag : {0.05, 0.2})
      for (Aim on : {Aim::kKnot, Aim::kString, Aim::kCell}) {
        Case up;
        up.motion = Motion::kUpdraft;
        up.radius_m = r;
        up.wind_drag_n_s_m = drag;
        up.rest_on = on;
        moving.push_back(up);
      }
    Case heavy;
    heavy.motion = Motion::kHeavyLanding;
    heavy.radius_m = r;
    heavy.speed_m_s = 30.0;
    moving.push_back(heavy);
  }
  std::vector<Case> out;
  for (int i = 0; i < kIntegratorCount; ++i)
    for (double dt : steps()) {
      std::size_t k = 0;
      for (Case c : throws)
        if (k++ % static_cast<std::size_t>(every) == 0) {
          c.integrator = static_cast<Integrator>(i);
          c.dt_s = dt;
          out.push_back(c);
        }
      for (Case c : moving) {
        c.integrator = static_cast<Integrator>(i);
        c.dt_s = dt;
        out.push_back(c);
      }
    }
  return out;
}

}  // namespace swish::through
