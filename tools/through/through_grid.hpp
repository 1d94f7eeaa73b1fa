#pragma once
// The through-the-net sweep (issue 12): balls of many sizes and speeds thrown
// at a pinned square net (tests/engine/data/flatnet.toml) at a knot, a
// string's middle and a cell's centre, on nets of several knot masses, and
// nets moving fast at slow balls, under every integrator and step. A run
// passes when no ball's centre ever crosses the net's surface
// (PassageWatch), or when the stability monitor stops it (a diagnosis, not a
// passage). CTest runs a sample; `swish_through` the whole grid.

#include <string>
#include <vector>

#include "engine/model.hpp"
#include "engine/state.hpp"

namespace swish::through {

enum class Aim { kKnot, kString, kCell };
enum class Motion {
  kThrown,        // a ball thrown at the resting net
  kUpdraft,       // a 5 kg ball resting on the net, the net blown up into it by a 60 m/s updraft
  kHeavyLanding,  // a 50 kg ball landing on the net at the case's speed
};

struct Case {
  Integrator integrator = Integrator::kSymplecticEuler;
  double dt_s = 0.001;
  double radius_m = 0.1;
  double speed_m_s = 5.0;
  int angle_deg = 0;  // from the net's normal, in the x-y plane
  Aim aim = Aim::kKnot;
  double knot_mass_kg = 0.2;  // the ball is 1 kg; 0.02 also stiffens the net as the light net
  Motion motion = Motion::kThrown;
  double wind_drag_n_s_m = 0.05;  // the updraft's drag per knot (and ball)
  Aim rest_on = Aim::kKnot;       // where the updraft's ball rests
};

struct Result {
  bool through = false;
  double through_t_s = 0.0;
  // How far past the net's surface the ball's centre went at any step's end
  // (its signed distance from the nearest cell, against the side it began
  // on; 0 when it never crossed), and when. A ball must stay on its side
  // throughout, not only at the end.
  double deepest_m = 0.0;
  double deepest_t_s = 0.0;
  bool diagnosed = false;  // the monitor stopped the run
  bool skipped = false;    // the integrator is not stable at this dt on this net (by the estimate)
  std::string message;
};

// A centre this far past the surface at a step's end counts as sunk through.
inline constexpr double kSinkTolerance = 1e-3;

// The scene the case runs (the --set list for flatnet.toml).
std::vector<std::string> overrides(const Case& c);
Result run(const std::string& flatnet_path, const Case& c);
// Any scene (a flat net's, with one ball), by the same measures.
Result run_scene(const std::string& path, const std::vector<std::string>& overrides, double radius_m,
                 bool skip_unstable = true);
// How far the ball's centre is from the flat net's surface, positive over
// it (or beside it), negative under it: the side by the parity of the cells
// a vertical ray from the centre crosses.
double signed_distance(const Model& m, const State& s, Eigen::Index ball);
std::string describe(const Case& c);

// Steps tried: 1 ms, 4 ms, 10 ms and 1/60 s.
std::vector<double> steps();
// The whole grid, or (sample) one in every `every` of its throws plus every
// moving-net case, for every integrator and step.
std::vector<Case> grid(int every = 1);

}  // namespace swish::through
