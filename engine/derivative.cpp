#include "engine/derivative.hpp"

#include <limits>
#include <vector>

#include "engine/effects/spring_pass.hpp"
#include "engine/parallel.hpp"

namespace swish {

namespace {

// The effects on the knots into `out`, each a KnotForceEffect; false if one
// is not (the derivative then sums all knots' forces in one pass per effect).
bool knot_effects(const Model& m, std::vector<const KnotForceEffect*>& out) {
  out.clear();
  for (const auto& effect : m.forces) {
    if (!effect->acts_on_knots()) continue;
    const auto* k = dynamic_cast<const KnotForceEffect*>(effect.get());
    if (k == nullptr) return false;
    out.push_back(k);
  }
  return true;
}

// The knots' forces as one team: each thread its range of knots through
// every effect in order (after its part of the spring pass and a barrier),
// so each knot's sum is the one the effects make in turn, on any number of
// threads, and a core touches the same knots all through.
void knot_forces_by_range(const Model& m, const State& s, ForceBuffers& buf,
                          const std::vector<const KnotForceEffect*>& effects, Profile& profile) {
  const bool hooke = m.has(Effect::kSprings), dashpot = m.has(Effect::kDampers);
  const bool springs = hooke || dashpot;
  const int parts = thread_count();
  if (springs) split_spring_pass(m, parts, buf);
  buf.f.resize(3, s.x.cols());
  const auto np = static_cast<std::size_t>(s.x.cols());
  parallel_team(true, [&](Team& team) {
    if (springs) {
      spring_part(m, s, hooke, dashpot, buf, team.part());
      team.barrier();
    }
    const std::size_t begin = team.begin(np), end = team.end(np);
    buf.f.middleCols(static_cast<Eigen::Index>(begin), static_cast<Eigen::Index>(end - begin)).setZero();
    for (const KnotForceEffect* e : effects) e->add_knot_forces(m, s, buf, begin, end);
  });
  for (const KnotForceEffect* e : effects) e->count_work(m, s, profile);
}

}  // namespace

std::size_t knot_grain(const Model& m) {
  return m.n_springs() >= kParallelSprings ? 0 : std::numeric_limits<std::size_t>::max();
}

void accumulate_forces(const Model& m, const State& s, ForceBuffers& buf, Profile& profile) {
  buf.bf.setZero(3, s.bx.cols());
  buf.btau.setZero(3, s.bx.cols());
  if (thread_count() > 1 && m.n_springs() >= kParallelSprings && knot_effects(m, buf.knot_effects)) {
    knot_forces_by_range(m, s, buf, buf.knot_effects, profile);
    for (const auto& effect : m.forces) effect->add_ball_forces(m, s, buf, profile);
    return;
  }
  buf.f.setZero(3, s.x.cols());
  for (const auto& effect : m.forces) {
    effect->add_net_forces(m, s, buf, profile);
    effect->add_ball_forces(m, s, buf, profile);
  }
}

void evaluate(const Model& m, const State& s, Rate& out, ForceBuffers& buf, Profile& profile) {
  ++profile.derivative_evaluations;
  accumulate_forces(m, s, buf, profile);
  out.resize_like(s);
  // Knots by the force pass's ranges (each core its own knots).
  parallel_for(
      static_cast<std::size_t>(s.x.cols()),
      [&](std::size_t begin, std::size_t end) {
        const auto b = static_cast<Eigen::Index>(begin), n = static_cast<Eigen::Index>(end - begin);
        out.x.middleCols(b, n) = s.v.middleCols(b, n);
        out.v.middleCols(b, n).noalias() = buf.f.middleCols(b, n) * m.inv_mass.segment(b, n).asDiagonal();
      },
      knot_grain(m));
  const Eigen::Index nb = s.bx.cols();
  out.bx = s.bv;
  for (Eigen::Index b = 0; b < nb; ++b) {
    const Throw& t = m.throws[static_cast<std::size_t>(b)];
    out.bv.col(b) = buf.bf.col(b) / t.mass_kg;
    out.bw.col(b) = buf.btau.col(b) / ball_inertia(t.mass_kg, t.radius_m);
    out.bq.col(b) = quaternion_rate(s.bq.col(b), s.bw.col(b));
  }
}

}  // namespace swish
