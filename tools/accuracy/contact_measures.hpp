#pragma once
// Quantities that converge through contact, followed over one run step by
// step: where a trajectory's RMS error stops shrinking once a ball meets the
// net (every impulse a kink, which knot is hit a matter of rounding), these
// stay functions of the continuous motion and shrink with the step.

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "engine/model.hpp"
#include "engine/state.hpp"

namespace swish::accuracy {

// The quantities, in the order of ContactMeasures::errors.
enum class Quantity { kFirstContactTime, kFirstContactPlace, kDeepestSag, kRestHeight, kEnergyLost, kCount };
inline constexpr int kQuantityCount = static_cast<int>(Quantity::kCount);
// Short name (a CSV column's stem) and a label with its unit, per Quantity.
const char* quantity_name(Quantity q);
const char* quantity_label(Quantity q);

struct ContactMeasures {
  // Per ball (in throw order): the first step after its throw at which
  // something other than gravity pushed it harder than gravity does (its
  // acceleration off g by more than |g|): time (s) and centre (m); NaN when
  // it never touched anything.
  std::vector<double> first_contact_s;
  std::vector<Eigen::Vector3d> first_contact_m;
  double deepest_sag_m = 0.0;        // the farthest any knot went from where the run began, m
  std::vector<double> end_height_m;  // each ball's centre height at the end, m
  double energy_lost_j = 0.0;        // the energy at the start and what throws brought, less the end's
  std::vector<double> errors(const ContactMeasures& reference) const;  // per Quantity, against a reference
};

// Follows a run: observe() after every step, finish() at the end.
class ContactFollower {
 public:
  // start: the run's first state (the knots' places the sag is measured from).
  ContactFollower(const Model& model, const State& start) : model_(model), start_x_(start.x) {}
  void observe(const State& s);
  ContactMeasures finish(const State& s, double energy_start_j, double injected_j, double energy_end_j);

 private:
  const Model& model_;
  ContactMeasures m_;
  Eigen::Matrix3Xd start_x_, last_bv_;
  double last_t_ = 0.0;
};

}  // namespace swish::accuracy
