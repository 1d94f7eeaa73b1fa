#include "engine/model.hpp"

#include "engine/effects/registry.hpp"

namespace swish {

const char* spring_kind_name(SpringKind kind) {
  switch (kind) {
    case SpringKind::kStructural:
      return "structural";
    case SpringKind::kShear:
      return "shear";
    case SpringKind::kBending:
      return "bending";
  }
  return "?";
}

const char* effect_name(Effect e) {
  switch (e) {
    case Effect::kGravity:
      return "gravity";
    case Effect::kSprings:
      return "springs";
    case Effect::kDampers:
      return "dampers";
    case Effect::kAirDrag:
      return "air_drag";
    case Effect::kWind:
      return "wind";
    case Effect::kMagnus:
      return "magnus";
    case Effect::kCellWind:
      return "cell_wind";
    case Effect::kNetGround:
      return "net_ground";
    case Effect::kBallGround:
      return "ball_ground";
    case Effect::kBallBall:
      return "ball_ball";
    case Effect::kBallNet:
      return "ball_net";
    case Effect::kBallFrame:
      return "ball_frame";
    case Effect::kBallSpin:
      return "ball_spin";
    case Effect::kStrainLimit:
      return "strain_limit";
    case Effect::kBallObstacle:
      return "ball_obstacle";
    case Effect::kNetObstacle:
      return "net_obstacle";
    case Effect::kCount:
      break;
  }
  return "?";
}

const char* integrator_name(Integrator i) {
  switch (i) {
    case Integrator::kExplicitEuler:
      return "explicit_euler";
    case Integrator::kSymplecticEuler:
      return "symplectic_euler";
    case Integrator::kMidpoint:
      return "midpoint";
    case Integrator::kRK4:
      return "rk4";
    case Integrator::kImplicitEuler:
      return "implicit_euler";
    case Integrator::kLocalGlobal:
      return "local_global";
    case Integrator::kCount:
      break;
  }
  return "?";
}

const char* integrator_label(Integrator i) {
  switch (i) {
    case Integrator::kExplicitEuler:
      return "explicit Euler";
    case Integrator::kSymplecticEuler:
      return "symplectic Euler";
    case Integrator::kMidpoint:
      return "midpoint";
    case Integrator::kRK4:
      return "RK4";
    case Integrator::kImplicitEuler:
      return "implicit Euler";
    case Integrator::kLocalGlobal:
      return "local-global";
    case Integrator::kCount:
      break;
  }
  return "?";
}

std::size_t Model::n_springs() const {
  std::size_t n = 0;
  for (const auto& s : springs) n += s.size();
  return n;
}

std::size_t Model::n_pinned() const {
  std::size_t n = 0;
  for (auto p : pinned) n += p ? 1 : 0;
  return n;
}

void Model::set_effects(const std::vector<Effect>& list) {
  on.fill(false);
  for (Effect e : list) on[static_cast<int>(e)] = true;
  forces.clear();
  for (int e = 0; e < kEffectCount; ++e)
    if (on[e])
      if (auto f = make_force_effect(static_cast<Effect>(e))) forces.push_back(std::move(f));
}

void Model::finalize() {
  const auto n = static_cast<std::size_t>(mass_kg.size());
  inv_mass.resize(mass_kg.size());
  for (std::size_t p = 0; p < n; ++p)
    inv_mass[static_cast<Eigen::Index>(p)] = pinned[p] ? 0.0 : 1.0 / mass_kg[static_cast<Eigen::Index>(p)];
  spring_i.clear();
  spring_j.clear();
  for (const SpringSet& s : springs) {
    spring_i.insert(spring_i.end(), s.i.begin(), s.i.end());
    spring_j.insert(spring_j.end(), s.j.begin(), s.j.end());
  }
  // Counting sort of spring ends by particle: entries in spring order per particle.
  adjacency_start.assign(n + 1, 0);
  for (const SpringSet& s : springs)
    for (std::size_t k = 0; k < s.size(); ++k) {
      ++adjacency_start[static_cast<std::size_t>(s.i[k]) + 1];
      ++adjacency_start[static_cast<std::size_t>(s.j[k]) + 1];
    }
  for (std::size_t p = 0; p < n; ++p) adjacency_start[p + 1] += adjacency_start[p];
  adjacency.assign(static_cast<std::size_t>(adjacency_start[n]), 0);
  adjacency_other.assign(adjacency.size(), 0);
  std::vector<std::int32_t> fill(adjacency_start.begin(), adjacency_start.end() - 1);
  std::int32_t global = 0;
  for (const SpringSet& s : springs)
    for (std::size_t k = 0; k < s.size(); ++k, ++global) {
      const auto at_i = static_cast<std::size_t>(fill[static_cast<std::size_t>(s.i[k])]++);
      const auto at_j = static_cast<std::size_t>(fill[static_cast<std::size_t>(s.j[k])]++);
      adjacency[at_i] = 2 * global;
      adjacency_other[at_i] = s.j[k];
      adjacency[at_j] = 2 * global + 1;
      adjacency_other[at_j] = s.i[k];
    }
}

}  // namespace swish
