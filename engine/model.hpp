#pragma once
// The Model: what the scene says, fixed once loaded. The engine only reads it.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "engine/contacts/obstacle.hpp"

namespace swish {

class ForceEffect;

// The three kinds of spring a net is woven from.
enum class SpringKind : int { kStructural = 0, kShear = 1, kBending = 2 };
inline constexpr int kSpringKinds = 3;
const char* spring_kind_name(SpringKind kind);

// One kind of spring: index pairs and rest lengths, one stiffness and damper
// coefficient for the whole kind (Jolt-style: an unused kind is an empty range).
struct SpringSet {
  std::vector<std::int32_t> i, j;  // particle indices (n_springs)
  std::vector<double> rest_m;      // rest lengths, m (n_springs)
  double stiffness_n_m = 0.0;      // Hooke constant ks, N/m
  double damper_n_s_m = 0.0;       // damper coefficient kd along the spring, N s/m
  std::size_t size() const { return i.size(); }
};

// Physical effects, in the canonical order the derivative sums them in (the
// ground effects last: they cancel what pushes into the ground). The Model
// lists only the ones the scene names; the force effects are in engine/effects/.
enum class Effect : int {
  kGravity = 0,
  kSprings,
  kDampers,
  kAirDrag,
  kWind,
  kMagnus,
  kCellWind,
  kNetGround,
  kBallGround,
  kBallBall,
  kBallNet,
  kBallFrame,
  kBallSpin,
  kStrainLimit,
  kBallObstacle,
  kNetObstacle,
  kCount
};
inline constexpr int kEffectCount = static_cast<int>(Effect::kCount);
// Scene-file name of an effect ("ball_net").
const char* effect_name(Effect e);

enum class Integrator : int {
  kExplicitEuler = 0,
  kSymplecticEuler,
  kMidpoint,
  kRK4,
  kImplicitEuler,
  kLocalGlobal,
  kCount
};
inline constexpr int kIntegratorCount = static_cast<int>(Integrator::kCount);
// Scene-file name of an integrator ("rk4").
const char* integrator_name(Integrator i);
// How a person writes it ("RK4", "implicit Euler"), for labels.
const char* integrator_label(Integrator i);

// A static capsule of the frame (rim or leg): segment a-b, radius.
struct Capsule {
  Eigen::Vector3d a, b;  // end points, m
  double radius_m = 0.0;
};

// One ball entering the scene at a given time.
struct Throw {
  double time_s = 0.0;
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_m_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d spin_rad_s = Eigen::Vector3d::Zero();
  double radius_m = 0.3;
  double mass_kg = 1.0;
};

// Stability monitor settings.
struct MonitorSettings {
  bool enabled = true;
  double max_speed_m_s = 1000.0;        // any particle or ball faster than this stops the run
  double energy_growth_j = 1.0;         // allowed growth beyond start + injected, J ...
  double energy_growth_fraction = 0.1;  // ... plus this fraction of the energy budget
  int energy_every_steps = 10;          // energy is checked every this many steps
};

struct Model {
  // Particles (n_particles): mass and whether pinned. inv_mass is 0 for pinned.
  Eigen::VectorXd mass_kg;
  Eigen::VectorXd inv_mass;
  std::vector<std::uint8_t> pinned;
  Eigen::Matrix3Xd rest_position_m;  // initial positions (3 x n_particles), m
  // Initial velocities (3 x n_particles), m/s, where the net starts moving
  // (at the end of settling); empty: at rest.
  Eigen::Matrix3Xd start_velocity_m_s;

  // Springs, one set per kind, indexed by SpringKind.
  std::array<SpringSet, kSpringKinds> springs;

  // The net's cells as triangles (three particle indices each), for balls
  // that are smaller than the mesh: with cells on, the net is a surface.
  std::vector<std::array<std::int32_t, 3>> cells;
  // The same triangles whether cells collide or not: the net's surface, for
  // telling which side of it a ball is on (net_passage.hpp).
  std::vector<std::array<std::int32_t, 3>> surface;

  // Static colliders.
  double ground_y_m = -1.0;         // ground plane y = ground_y_m, normal +y
  std::vector<Capsule> capsules;    // the frame
  std::vector<Obstacle> obstacles;  // [[obstacles]]: planes, boxes, spheres, capsules, meshes

  // World constants.
  Eigen::Vector3d gravity_m_s2{0.0, -9.8, 0.0};
  double air_drag_n_s_m = 0.0;  // linear drag coefficient per particle/ball, N s/m
  // wind: drag relative to air moving at wind_m_s, c (w - v) on every particle and ball.
  Eigen::Vector3d wind_m_s{0.0, 0.0, 0.0};
  double wind_drag_n_s_m = 0.05;           // N s/m per particle and ball
  double epsilon_m = 0.01;                 // collision tolerance
  double restitution = 0.5;                // ground and net restitution
  double friction = 0.3;                   // ground friction coefficient
  double rest_speed_m_s = 0.05;            // normal approach speeds below this do not bounce
  double ball_restitution = 0.5;           // ball-ball, ball-net, ball-frame
  double ball_friction = 0.3;              // ball contact friction (spin)
  double max_stretch = 0.1;                // strain_limit: a string may reach (1 + this) times its rest length
  double net_rolling_resistance = 0.05;    // a rolling ball loses c N of force to the net's give (spin)
  double ground_rolling_resistance = 0.0;  // the same on the ground (spin)

  // Balls enter the scene by this schedule, sorted by time.
  std::vector<Throw> throws;

  // Effects on (on[e]), and the force effects among them as objects, in the
  // canonical order of Effect (engine/effects/): what the derivative, the
  // implicit solve, the estimate and the monitor loop over.
  std::array<bool, kEffectCount> on{};
  std::vector<std::shared_ptr<ForceEffect>> forces;

  Integrator integrator = Integrator::kRK4;
  double dt_s = 0.001;
  double cg_tolerance = 1e-8;  // implicit Euler: relative residual of the CG solve
  int cg_max_iterations = 200;
  int lg_iterations = 10;       // local_global: local-global iterations a step (at most, with a tolerance)
  bool lg_chebyshev = true;     // local_global: Chebyshev acceleration of the iterations (Wang 2015)
  int lg_anderson = 0;          // local_global: Anderson acceleration's window (0: off; on, it replaces Chebyshev)
  double lg_tolerance_m = 0.0;  // local_global: the iterations stop when one moves no knot this far (0: never)

  MonitorSettings monitor;

  std::size_t n_particles() const { return static_cast<std::size_t>(mass_kg.size()); }
  std::size_t n_springs() const;
  std::size_t n_pinned() const;
  bool has(Effect e) const { return on[static_cast<int>(e)]; }
  // Sets the effects on (any order, duplicates ignored) and builds their force objects.
  void set_effects(const std::vector<Effect>& list);
  // Derives what follows from the rest: inv_mass from mass_kg and pinned, and
  // the spring adjacency. Call after changing particles or springs.
  void finalize();

  // Derived by finalize(), (n_springs in all, kinds in order): spring k of the
  // whole net is spring k - offset of its kind. For particle p, the springs
  // pulling on it are adjacency[adjacency_start[p] .. adjacency_start[p+1]),
  // each entry 2 k (p is the spring's i end) or 2 k + 1 (its j end).
  std::vector<std::int32_t> adjacency_start, adjacency;
  // The particle at the other end of each adjacency entry's spring.
  std::vector<std::int32_t> adjacency_other;
  // Derived by finalize(): the ends of every spring of the net, kinds in order (n_springs).
  std::vector<std::int32_t> spring_i, spring_j;
};

}  // namespace swish
