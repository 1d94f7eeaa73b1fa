#pragma once
// A force effect: one physical effect as one unit. It gives, in one place,
// its forces on knots and balls, the linear part of those forces (which the
// implicit solve and the stable-step estimate both read), the energy it
// stores, and the power it puts in from outside (for the monitor's energy
// budget). The derivative, the implicit solve, the estimate and the monitor
// loop over the Model's list, which holds only the effects the scene names.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

#include "engine/model.hpp"
#include "engine/profile.hpp"
#include "engine/state.hpp"

namespace swish {

struct Energy;

class KnotForceEffect;

// Which springs each thread of a force pass computes: part t of a team of
// `parts` owns particles [begin(t), end(t)) and the springs whose i end is
// one of them, as runs of consecutive springs of one kind (a few per kind on
// a net built row by row). Made by spring_pass for its model and team size;
// any runs that cover each kind's springs once give the same forces (only
// the cache traffic differs), so they are remade when the kinds' sizes or
// the team size change.
struct SpringRuns {
  struct Run {
    std::uint8_t kind;
    std::size_t begin, end;  // springs [begin, end) of the kind
  };
  std::array<std::size_t, kSpringKinds> sizes{};
  int parts = 0;
  std::vector<std::vector<Run>> of_part;
};

// The derivative's force buffers, reused across calls.
struct ForceBuffers {
  Eigen::Matrix3Xd f;                                // knot forces (3 x n_particles), N
  Eigen::Matrix3Xd spring_f;                         // each spring's force on its i end (3 x n_springs), N
  Eigen::Matrix3Xd bf;                               // ball forces (3 x n_balls), N
  Eigen::Matrix3Xd btau;                             // ball torques (3 x n_balls), N m
  SpringRuns runs;                                   // the force pass's split among threads
  std::vector<const KnotForceEffect*> knot_effects;  // the derivative's list, reused
};

// The linear part of the effects' forces: along each spring of kind k,
// -ks (|d| - L0) d/|d| - kd ((v_i - v_j) . u) u, and -c v on every body.
// The implicit solve builds its spring blocks and its diagonal from it; the
// stable-step estimate its stiffness, damping and drag.
struct LinearTerms {
  bool stiffness = false;                            // some effect acts as a spring
  bool damping = false;                              // some effect damps along the springs
  std::array<double, kSpringKinds> stiffness_n_m{};  // ks per spring kind
  std::array<double, kSpringKinds> damper_n_s_m{};   // kd per spring kind
  double drag_n_s_m = 0.0;                           // c of -c v, per body
};

class ForceEffect {
 public:
  virtual ~ForceEffect() = default;
  // Which effect it is.
  virtual Effect id() const = 0;
  // Adds its forces on the knots (buf.f), and its work to `profile`.
  virtual void add_net_forces(const Model& /*m*/, const State& /*s*/, ForceBuffers& /*buf*/,
                              Profile& /*profile*/) const {}
  // Adds its forces and torques on the balls (buf.bf, buf.btau). A ball's
  // force depends on that ball's own state only (the collision stage asks
  // for one ball's load on the ground).
  virtual void add_ball_forces(const Model& /*m*/, const State& /*s*/, ForceBuffers& /*buf*/,
                               Profile& /*profile*/) const {}
  // Adds the linear part of its forces; an effect the solve takes explicitly adds nothing.
  virtual void add_linear_terms(const Model& /*m*/, LinearTerms& /*terms*/) const {}
  // Adds the energy it stores at s (gravitational, elastic), J.
  virtual void add_energy(const Model& /*m*/, const State& /*s*/, Energy& /*e*/) const {}
  // Whether it puts energy in from outside (then the monitor asks power_in).
  virtual bool puts_power_in() const { return false; }
  // The power it puts in at s, W.
  virtual double power_in(const Model& /*m*/, const State& /*s*/) const { return 0.0; }
  // Whether it has forces on the knots at all (false: balls only).
  virtual bool acts_on_knots() const { return true; }
};

// An effect whose force on each knot needs only that knot's state and what
// the effects before it added to the knot (and, for the springs and dampers,
// the spring pass's per-spring forces, spring_pass.hpp): the derivative can
// then give each thread a range of knots for every effect in turn, so one
// core reads and writes the same knots all through the pass.
class KnotForceEffect : public ForceEffect {
 public:
  // Adds its forces on knots [begin, end) to buf.f.
  virtual void add_knot_forces(const Model& m, const State& s, ForceBuffers& buf, std::size_t begin,
                               std::size_t end) const = 0;
  // Counts in `profile` the work add_net_forces would count.
  virtual void count_work(const Model& m, const State& s, Profile& profile) const = 0;
  // All knots, then the work.
  void add_net_forces(const Model& m, const State& s, ForceBuffers& buf, Profile& profile) const override {
    add_knot_forces(m, s, buf, 0, static_cast<std::size_t>(s.x.cols()));
    count_work(m, s, profile);
  }
};

// The linear terms of all the Model's effects.
LinearTerms linear_terms(const Model& m);

// The Model's force effect of type T, or null when the scene does not name
// it (for the loader, to set an effect's own parameters).
template <typename T>
T* find_effect(Model& m) {
  for (const auto& f : m.forces)
    if (auto* e = dynamic_cast<T*>(f.get())) return e;
  return nullptr;
}

}  // namespace swish
