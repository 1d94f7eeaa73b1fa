#pragma once
// What the contact tests share: a ball thrown from a point, a state with
// every ball in it, and a ball shot down at a small net at a given speed.

#include <gtest/gtest.h>

#include <algorithm>

#include "engine/net_builder.hpp"
#include "engine/simulation.hpp"
#include "tests/engine/test_models.hpp"

namespace swish::test {

inline Throw ball_at(Eigen::Vector3d x, Eigen::Vector3d v, double r = 0.3, double mass = 1.0) {
  Throw t;
  t.position_m = x;
  t.velocity_m_s = v;
  t.radius_m = r;
  t.mass_kg = mass;
  return t;
}

inline State with_all_balls(const Model& m) {
  State s = initial_state(m);
  while (static_cast<std::size_t>(s.n_balls()) < m.throws.size()) spawn_ball(m, s);
  return s;
}

// A 10 x 10 flat net of spacing 0.22 m pinned at its border, and a ball of
// radius 0.05 m (smaller than the mesh) shot down at it at `speed`: at the
// middle of a cell, of a string, and at a knot. It must stay on its side.
inline void shoot_through_mesh(double speed) {
  const Eigen::Vector3d aims[] = {{0.0, 1.5, 0.0}, {0.0, 1.5, 0.11}, {0.11, 1.5, 0.11}, {0.05, 1.5, -0.03}};
  for (Integrator integ : test::all_integrators())
    for (const Eigen::Vector3d& aim : aims) {
      NetSpec spec;
      spec.shape = NetShape::kFlat;
      spec.origin_m = {0, 1, 0};
      spec.size_m = {1.98, 0, 1.98};
      spec.points = {10, 1, 10};
      spec.pins = {"border"};
      spec.springs[0] = {true, 2500.0, 50.0};
      spec.springs[1] = {true, 1000.0, 20.0};
      spec.springs[2] = {true, 500.0, 10.0};
      NetGeometry g = build_net(spec);
      Model m;
      m.rest_position_m = g.x;
      m.mass_kg = g.mass_kg;
      m.pinned = g.pinned;
      m.springs = g.springs;
      m.cells = g.cells;
      m.finalize();
      m.set_effects({Effect::kGravity, Effect::kSprings, Effect::kDampers, Effect::kBallNet});
      m.integrator = integ;
      m.throws = {ball_at(aim, {0, -speed, 0}, 0.05, 0.5)};
      State s = initial_state(m);
      Simulation sim(m, s);
      double lowest_gap = 1e9;
      for (int k = 0; k < 1000; ++k) {
        sim.step(s);
        // Through the net, the ball would fall below its lowest knot.
        lowest_gap = std::min(lowest_gap, s.bx(1, 0) - s.x.row(1).minCoeff());
      }
      EXPECT_GT(lowest_gap, 0.0) << integrator_name(integ) << " at " << speed << " m/s aimed at " << aim.transpose()
                                 << ": the ball went through the net";
    }
}

}  // namespace swish::test
