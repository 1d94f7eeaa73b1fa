#pragma once
// Gravity: m g on every knot and ball (the Model's gravity_m_s2), and the
// gravitational energy, measured from the ground plane.

#include "engine/effects/effect.hpp"

namespace swish {

class Gravity final : public KnotForceEffect {
 public:
  Effect id() const override { return Effect::kGravity; }
  void add_knot_forces(const Model& m, const State& s, ForceBuffers& buf, std::size_t begin,
                       std::size_t end) const override;
  void count_work(const Model& m, const State& s, Profile& profile) const override;
  void add_ball_forces(const Model& m, const State& s, ForceBuffers& buf, Profile& profile) const override;
  void add_energy(const Model& m, const State& s, Energy& e) const override;
};

// The gravitational energy of a body of `mass_kg` at x, J (0 without gravity).
double height_energy(const Model& m, double mass_kg, const Eigen::Vector3d& x);

}  // namespace swish
