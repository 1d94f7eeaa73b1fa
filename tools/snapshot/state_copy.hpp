#pragma once
// A frame's state as a snapshot baseline keeps it: the knots' and balls'
// positions and the balls' orientations, in full precision, so that a run can
// say how far the simulation moved from the baseline's and draw the
// baseline's state again (the renderer reads nothing else of a State).
//
// The file (frame_00015.state) is little-endian: "SWSTATE1", the knot and
// ball counts as uint32, the time as a double, then the knots' x, y, z, the
// balls' centres x, y, z and their quaternions w, x, y, z, all doubles.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "engine/state.hpp"

namespace swish::snapshot {

struct StateCopy {
  double t_s = 0.0;
  Eigen::Matrix3Xd knots;         // 3 x n_particles, m
  Eigen::Matrix3Xd balls;         // 3 x n_balls, m
  Eigen::Matrix4Xd orientations;  // 4 x n_balls, (w, x, y, z)
};

StateCopy copy_of(const State& s);

// A State the renderer can draw: positions and orientations from the copy,
// velocities zero.
State drawable_state(const StateCopy& c);

// The file's bytes, and back. read_state_copy throws std::runtime_error
// naming the file when it is missing, short or not such a file.
std::vector<char> encode_state_copy(const StateCopy& c);
void write_state_copy(const std::string& path, const StateCopy& c);
StateCopy read_state_copy(const std::string& path);
// The same from the file's bytes; `name` is the file's, for the errors.
StateCopy decode_state_copy(const std::string& bytes, const std::string& name);

// How far a run's state is from the baseline's.
struct Displacement {
  bool same_counts = true;  // same number of knots and of balls
  double largest_knot_m = 0.0;
  Eigen::Index largest_knot = -1;  // the knot that moved most (-1: none moved)
  std::vector<double> ball_m;      // how far each ball moved
  double largest_m() const;        // of the knots and balls
};
Displacement displacement(const StateCopy& baseline, const StateCopy& now);

// "largest knot displacement 3.1 mm (knot 212), ball 0 moved 12 mm", or
// what does not match ("the net has 400 knots, the baseline's 225").
std::string describe(const Displacement& d, const StateCopy& baseline, const StateCopy& now);

// A length for people: "0.04 mm", "3.1 mm", "1.20 m".
std::string length_text(double m);

}  // namespace swish::snapshot
