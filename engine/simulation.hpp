#pragma once
// The step: one short list of stages, each with one job.

#include "engine/contacts/collisions.hpp"
#include "engine/integrators/integrators.hpp"
#include "engine/model.hpp"
#include "engine/monitor.hpp"
#include "engine/profile.hpp"
#include "engine/state.hpp"

namespace swish {

class Simulation {
 public:
  // The model must outlive the simulation; s is the state it will step.
  Simulation(const Model& model, const State& s);

  // One step of dt: throw the balls that are due (their energy counted as
  // injected), integrate the coupled system, limit strain (when the scene
  // names it), answer collisions (what they lift counted as injected), count
  // the outside effects' work over the step (the wind's), advance time, and
  // check stability (which throws InstabilityError and leaves s at the
  // failed state). Throws StopRequested,
  // before changing s, once a stop was requested (limits.hpp).
  void step(State& s);

  // Steps until s.t_s reaches t_end_s (to within half a step).
  void run_until(State& s, double t_end_s);

  const Profile& profile() const { return profile_; }
  const StabilityMonitor& monitor() const { return monitor_; }

 private:
  void throw_due_balls(State& s);
  const Model& model_;
  IntegratorBuffers integ_;
  CollisionBuffers collide_;
  Profile profile_;
  StabilityMonitor monitor_;
};

}  // namespace swish
