#include "tools/through/through_grid.hpp"

#include <cmath>
#include <sstream>

#include "engine/contacts/net_passage.hpp"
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
  const double ax = c.aim == Aim::kKnot ? 0.0 : 0.1, az = c.aim == Aim::kCell ? 0.1 : 0.0;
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
  }
  o.push_back("simulation.duration_s=" + num(duration));
  o.push_back("throws=[{time_s=0.0,position_m=" + vec(px, py, pz) + ",velocity_m_s=" + vec(vx, vy, 0.0) +
              ",radius_m=" + num(c.radius_m) + ",mass_kg=" + num(mass) + "}]");
  return o;
}

Result run(const std::string& flatnet_path, const Case& c) {
  Result r;
  const Scene sc = load_scene(flatnet_path, overrides(c));
  const Model& m = sc.model;
  if (c.integrator != Integrator::kImplicitEuler &&
      estimate_stability(m).max_dt_s[static_cast<int>(c.integrator)] < m.dt_s) {
    r.skipped = true;
    return r;
  }
  State s = initial_state(m);
  Simulation sim(m, s);
  PassageWatch watch(m);
  watch.look(s);
  try {
    while (s.t_s < sc.duration_s - 0.5 * m.dt_s) {
      sim.step(s);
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
    o << "5 kg ball r " << c.radius_m << " m resting, net blown up at 60 m/s";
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
  for (double r : {0.1, 0.3}) {
    Case up;
    up.motion = Motion::kUpdraft;
    up.radius_m = r;
    moving.push_back(up);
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
