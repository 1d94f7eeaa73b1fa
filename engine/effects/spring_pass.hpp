#pragma once
// The pass over the net's springs: the effects that act along a spring
// (springs.hpp's Hooke's law, dampers.hpp's dashpot) summed per spring in one
// read of its ends, each spring's force written on its own, then gathered
// onto the knots in a fixed order.

#include <Eigen/Core>

#include "engine/effects/effect.hpp"

namespace swish {

// Below this many springs a force pass runs on one thread (the hand-off
// costs more than the second core gains).
inline constexpr std::size_t kParallelSprings = 8192;

// Adds to buf.f the along-spring forces of the laws that are on (buf.spring_f
// holds each spring's force on its i end), counting each law's work.
void spring_pass(const Model& m, const State& s, bool hooke, bool dashpot, ForceBuffers& buf, Profile& profile);

// The spring pass in the pieces a team of threads runs (accumulate_forces):
// split_spring_pass once per call, then each thread its part's springs into
// buf.spring_f (spring_part), a barrier, and each its knots' gather
// (gather_spring_range, through the Springs or Dampers effect). The same
// forces as spring_pass, bit for bit.
void split_spring_pass(const Model& m, int parts, ForceBuffers& buf);
void spring_part(const Model& m, const State& s, bool hooke, bool dashpot, ForceBuffers& buf, int part);
void gather_spring_range(const Model& m, ForceBuffers& buf, std::size_t begin, std::size_t end);
// Counts the laws' work of one spring pass.
void count_spring_work(const Model& m, bool hooke, bool dashpot, Profile& profile);

// per_particle += the per-spring values gathered onto their particles: + on
// the i end, - on the j end, each particle's sum in a fixed order.
void gather_spring_values(const Model& model, const Eigen::Matrix3Xd& per_spring, Eigen::Matrix3Xd& per_particle);

}  // namespace swish
