#pragma once
// Friction and rolling resistance at the ball-net contacts an implicit step
// held in its solve (implicit Euler's contact rows, local-global's holds),
// from each contact's normal impulse, by the collision stage's rules
// (contact_response.hpp). The balls take their side at once; the net's side
// is summed as a momentum per knot, for the integrator to give through its
// own system: a light knot on stiff springs moves over a step as the step's
// matrix says, not as a free particle, and given the free-mass reaction the
// peer net's knots were thrown far enough to stretch their springs by many
// times the energy the friction took.

#include <array>
#include <cstdint>
#include <vector>

#include "engine/contacts/contact_response.hpp"
#include "engine/model.hpp"
#include "engine/state.hpp"

namespace swish {

// A contact that pushed over the step: the net's point sum w_k x_k, the
// normal from it towards the ball's centre, its normal impulse (N s), and
// the point's mobility along the surface (its velocity change per unit of
// tangential impulse) for sizing the friction impulse.
struct HeldContact {
  std::int32_t ball = 0;
  int n = 1;
  std::array<std::int32_t, 3> knot{};
  std::array<double, 3> w{};
  Eigen::Vector3d normal = Eigen::Vector3d::UnitY();
  double impulse = 0.0;
  double mobility = 0.0;
};

// Answers each contact in order, ball by ball, on the velocities in s (the
// step's new ones): stop the ball against the point if its friction and
// rolling resistance can, else a Coulomb impulse and rolling resistance;
// then, over all of a ball's contacts as one support, stop it if they can
// together (stop_on_net). The net's side goes into `reaction` (3 x
// n_particles, set to zero first when there are contacts). Returns whether
// there is any; `reaction` is meaningful only then.
bool held_friction(const Model& m, State& s, const std::vector<HeldContact>& contacts, NetSupport& support,
                   Eigen::Matrix3Xd& reaction);

}  // namespace swish
