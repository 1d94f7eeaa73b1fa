#pragma once
// The pass over the net's springs: the effects that act along a spring
// (springs.hpp's Hooke's law, dampers.hpp's dashpot) summed per spring in one
// read of its ends, each spring's force written on its own, then gathered
// onto the knots in a fixed order.

#include <Eigen/Core>

#include "engine/effects/effect.hpp"

namespace swish {

// Adds to buf.f the along-spring forces of the laws that are on (buf.spring_f
// holds each spring's force on its i end), counting each law's work.
void spring_pass(const Model& m, const State& s, bool hooke, bool dashpot, ForceBuffers& buf, Profile& profile);

// per_particle += the per-spring values gathered onto their particles: + on
// the i end, - on the j end, each particle's sum in a fixed order.
void gather_spring_values(const Model& model, const Eigen::Matrix3Xd& per_spring, Eigen::Matrix3Xd& per_particle);

}  // namespace swish
