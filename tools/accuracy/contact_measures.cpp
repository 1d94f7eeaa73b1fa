#include "tools/accuracy/contact_measures.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace swish::accuracy {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// |a - b| with NaN meaning "never": two nevers agree, one is infinitely off.
double apart(double a, double b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b) ? 0.0 : kInf;
  return std::abs(a - b);
}

}  // namespace

const char* quantity_name(Quantity q) {
  switch (q) {
    case Quantity::kFirstContactTime:
      return "first_contact_time";
    case Quantity::kFirstContactPlace:
      return "first_contact_place";
    case Quantity::kDeepestSag:
      return "deepest_sag";
    case Quantity::kRestHeight:
      return "end_height";
    case Quantity::kEnergyLost:
      return "energy_lost";
    case Quantity::kCount:
      break;
  }
  return "?";
}

const char* quantity_label(Quantity q) {
  switch (q) {
    case Quantity::kFirstContactTime:
      return "first contact's time (s)";
    case Quantity::kFirstContactPlace:
      return "first contact's place (m)";
    case Quantity::kDeepestSag:
      return "net's deepest sag (m)";
    case Quantity::kRestHeight:
      return "balls' height at the end (m)";
    case Quantity::kEnergyLost:
      return "energy lost (J)";
    case Quantity::kCount:
      break;
  }
  return "?";
}

std::vector<double> ContactMeasures::errors(const ContactMeasures& ref) const {
  std::vector<double> e(kQuantityCount, 0.0);
  auto at = [&e](Quantity q) -> double& { return e[static_cast<std::size_t>(q)]; };
  if (first_contact_s.size() != ref.first_contact_s.size() || end_height_m.size() != ref.end_height_m.size()) {
    // A ball missing from one run: every per-ball quantity is off.
    at(Quantity::kFirstContactTime) = at(Quantity::kFirstContactPlace) = at(Quantity::kRestHeight) = kInf;
  } else {
    for (std::size_t b = 0; b < first_contact_s.size(); ++b) {
      const double dt = apart(first_contact_s[b], ref.first_contact_s[b]);
      at(Quantity::kFirstContactTime) = std::max(at(Quantity::kFirstContactTime), dt);
      const double dx = std::isfinite(dt) && !std::isnan(first_contact_s[b])
                            ? (first_contact_m[b] - ref.first_contact_m[b]).norm()
                            : (std::isfinite(dt) ? 0.0 : kInf);
      at(Quantity::kFirstContactPlace) = std::max(at(Quantity::kFirstContactPlace), dx);
      at(Quantity::kRestHeight) = std::max(at(Quantity::kRestHeight), std::abs(end_height_m[b] - ref.end_height_m[b]));
    }
  }
  at(Quantity::kDeepestSag) = std::abs(deepest_sag_m - ref.deepest_sag_m);
  at(Quantity::kEnergyLost) = std::abs(energy_lost_j - ref.energy_lost_j);
  return e;
}

void ContactFollower::observe(const State& s) {
  if (s.x.cols() > 0 && s.x.cols() == start_x_.cols())
    m_.deepest_sag_m = std::max(m_.deepest_sag_m, (s.x - start_x_).colwise().norm().maxCoeff());
  const double h = s.t_s - last_t_;
  const Eigen::Vector3d g = model_.gravity_m_s2;
  // Harder than gravity: an acceleration off g by more than |g| (or 1 m/s^2
  // without gravity). Drag and the Magnus force stay below it at a ball's
  // speeds in flight; any contact the study can tell apart exceeds it.
  const double harder = std::max(g.norm(), 1.0);
  for (Eigen::Index b = 0; b < s.bv.cols(); ++b) {
    const auto i = static_cast<std::size_t>(b);
    if (i >= m_.first_contact_s.size()) {
      m_.first_contact_s.push_back(kNaN);
      m_.first_contact_m.emplace_back(Eigen::Vector3d::Constant(kNaN));
      continue;  // thrown in this step: its velocity before the step is not the state's
    }
    if (!std::isnan(m_.first_contact_s[i]) || !(h > 0.0)) continue;
    const Eigen::Vector3d a = (s.bv.col(b) - last_bv_.col(b)) / h;
    if ((a - g).norm() > harder) {
      m_.first_contact_s[i] = s.t_s;
      m_.first_contact_m[i] = s.bx.col(b);
    }
  }
  last_bv_ = s.bv;
  last_t_ = s.t_s;
}

ContactMeasures ContactFollower::finish(const State& s, double energy_start_j, double injected_j, double energy_end_j) {
  m_.end_height_m.clear();
  for (Eigen::Index b = 0; b < s.bx.cols(); ++b) m_.end_height_m.push_back(s.bx(1, b));
  m_.energy_lost_j = energy_start_j + injected_j - energy_end_j;
  return m_;
}

}  // namespace swish::accuracy
