// The local-global step: see local_global.hpp.

#include "engine/integrators/local_global.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/contacts/net_contacts.hpp"
#include "engine/derivative.hpp"
#include "engine/parallel.hpp"

namespace swish {

namespace {

// The forces of every effect but the springs and dampers (which the
// iterations take), at the step's start.
void outside_forces(const Model& m, const State& s, ForceBuffers& buf, Profile& prof) {
  buf.f.setZero(3, s.x.cols());
  buf.bf.setZero(3, s.bx.cols());
  buf.btau.setZero(3, s.bx.cols());
  for (const auto& effect : m.forces) {
    if (effect->id() == Effect::kSprings || effect->id() == Effect::kDampers) continue;
    effect->add_net_forces(m, s, buf, prof);
    effect->add_ball_forces(m, s, buf, prof);
  }
}

// Knots per thread's share below which the local step runs on one thread:
// a knot's right-hand side costs about 0.1 us, a hand-off about 1 us.
constexpr std::size_t kKnotGrain = 1024;

void per_spring_constants(const Model& m, const LinearTerms& terms, double h, LocalGlobalBuffers& b) {
  b.h2ks.clear();
  b.hkd.clear();
  b.rest.clear();
  for (int kind = 0; kind < kSpringKinds; ++kind) {
    const SpringSet& set = m.springs[static_cast<std::size_t>(kind)];
    b.h2ks.insert(b.h2ks.end(), set.size(), h * h * terms.stiffness_n_m[static_cast<std::size_t>(kind)]);
    b.hkd.insert(b.hkd.end(), set.size(), h * terms.damper_n_s_m[static_cast<std::size_t>(kind)]);
    b.rest.insert(b.rest.end(), set.rest_m.begin(), set.rest_m.end());
  }
}

// Per free knot p, the right-hand side's part that the iterations do not change:
//   m_p y_p + h c x_p + h^2 (f_p + c v_p) + h sum kd (x_p - x_o)
//   + sum over pinned o of (h kd + h^2 ks) x_o,
// sums over p's springs to o, all at the step's start.
void fixed_rhs(const Model& m, const State& s, double h, double drag, LocalGlobalBuffers& b) {
  const auto& knot_of = b.matrix.knot_of();
  const auto& row_of = b.matrix.row_of();
  b.base.resize(3, s.x.cols());
  parallel_for(
      knot_of.size(),
      [&](std::size_t begin, std::size_t end) {
        for (std::size_t r = begin; r < end; ++r) {
          const std::int32_t p = knot_of[r];
          const Eigen::Vector3d xp = s.x.col(p), vp = s.v.col(p);
          Eigen::Vector3d acc = m.mass_kg[p] * (xp + h * vp) + h * drag * xp + h * h * (b.forces.f.col(p) + drag * vp);
          for (auto e = static_cast<std::size_t>(m.adjacency_start[static_cast<std::size_t>(p)]);
               e < static_cast<std::size_t>(m.adjacency_start[static_cast<std::size_t>(p) + 1]); ++e) {
            const auto k = static_cast<std::size_t>(m.adjacency[e] >> 1);
            const std::int32_t o = m.adjacency_other[e];
            const Eigen::Vector3d xo = s.x.col(o);
            if (row_of[static_cast<std::size_t>(o)] < 0) acc += (b.hkd[k] + b.h2ks[k]) * xo;
            acc += b.hkd[k] * (xp - xo);
          }
          b.base.col(p) = acc;
        }
      },
      kKnotGrain);
}

// Free knot p's right-hand side at the iterate x: the local step summed into
// the fixed part. Per spring to o, with d = x_p - x_o:
// - the spring: d projected to its rest length, h^2 ks r d / |d|;
// - the damper: of the ends' relative motion over the step, w = d - d_n, the
//   part across the spring, q = w - (u . w) u with u = d / |d|, as h kd q.
//   The dashpot's dissipation h/2 kd (u . w / h)^2 is the least of
//   kd / (2 h) |w - q|^2 over q across u, so it too is a local step (q) and
//   a constant Laplacian (h kd L in A): only the part along the spring damps.
Eigen::Vector3d rhs_at(const Model& m, const Eigen::Matrix3Xd& x, const LocalGlobalBuffers& b, std::int32_t p) {
  const Eigen::Matrix3Xd& x0 = *b.x0;
  const Eigen::Vector3d xp = x.col(p), xp0 = x0.col(p);
  Eigen::Vector3d acc = b.base.col(p);
  for (auto e = static_cast<std::size_t>(m.adjacency_start[static_cast<std::size_t>(p)]);
       e < static_cast<std::size_t>(m.adjacency_start[static_cast<std::size_t>(p) + 1]); ++e) {
    const auto k = static_cast<std::size_t>(m.adjacency[e] >> 1);
    const std::int32_t o = m.adjacency_other[e];
    const Eigen::Vector3d d = xp - x.col(o);
    const double l = d.norm();
    if (!(l > 0.0)) continue;
    acc += (b.h2ks[k] * b.rest[k] / l) * d;
    const double hkd = b.hkd[k];
    if (hkd == 0.0) continue;
    const Eigen::Vector3d u = d / l, w = d - (xp0 - x0.col(o));
    acc += hkd * (w - u.dot(w) * u);
  }
  return acc;
}

// One plain local-global iteration from x: the local step fused into the
// right-hand side, then the global solve. Writes the free knots of out; its
// pinned knots must already be where they stay.
void iterate_once(const Model& m, const Eigen::Matrix3Xd& x, LocalGlobalBuffers& b, Eigen::Matrix3Xd& out,
                  bool hold = false) {
  const auto& knot_of = b.matrix.knot_of();
  b.rhs.resize(static_cast<Eigen::Index>(knot_of.size()), 3);
  parallel_for(
      knot_of.size(),
      [&](std::size_t begin, std::size_t end) {
        for (std::size_t r = begin; r < end; ++r)
          b.rhs.row(static_cast<Eigen::Index>(r)) = rhs_at(m, x, b, knot_of[r]).transpose();
      },
      kKnotGrain);
  b.matrix.solve(b.rhs);
  if (hold && !b.balls.empty()) {
    if (b.choose_holds) choose_holds(m, *b.start, b.h, b.longest_edge_m, b.matrix, b.rhs, b.balls, b.holds);
    b.choose_holds = false;
    apply_holds(b.balls, b.holds, b.rhs);
  }
  for (std::size_t r = 0; r < knot_of.size(); ++r)
    out.col(knot_of[r]) = b.rhs.row(static_cast<Eigen::Index>(r)).transpose();
}

// Chebyshev's under-relaxation, and the plain iterations before it starts (Wang 2015).
constexpr double kGamma = 0.9;
constexpr int kPlainFirst = 2;
// Iterations of the plain method run to measure its spectral radius.
constexpr int kRhoProbe = 40;

// Below this fraction of the positions' own size an update is rounding, not
// convergence (about 500 ulps): the probe's ratios stop there.
constexpr double kRoundingFloor = 1e-13;

// The plain iteration's spectral radius from the step at hand: the ratio its
// updates shrink by, over the probe's last ten iterations (on a copy), or
// over the ten before its updates reach rounding: where the iteration
// converges within the probe, later ratios are rounding's (near 1 when
// measured there, which made Chebyshev over-relax a fast iteration).
double measure_rho(const Model& m, LocalGlobalBuffers& b) {
  Eigen::Matrix3Xd x = b.x, next = b.x;
  std::vector<double> change;
  const double floor = kRoundingFloor * b.x.norm();
  for (int k = 0; k < kRhoProbe; ++k) {
    iterate_once(m, x, b, next);
    change.push_back((next - x).norm());
    if (!(change.back() > floor)) break;
    x.swap(next);
  }
  if (!(change.back() > floor)) change.pop_back();
  if (change.size() < 2) return 0.0;
  const std::size_t span = std::min<std::size_t>(10, change.size() - 1);
  const double late = change.back(), early = change[change.size() - 1 - span];
  if (!(early > 0.0)) return 0.0;
  return std::clamp(std::pow(late / early, 1.0 / static_cast<double>(span)), 0.0, 0.9999);
}

// Whether some free knot is within reach of where a ball will be.
bool balls_near(const LocalGlobalBuffers& b, const Eigen::Matrix3Xd& x) {
  for (const HeldBall& ball : b.balls) {
    const double reach = ball.radius_m + 2.0 * b.longest_edge_m + (ball.at - ball.from).norm();
    for (std::int32_t p : b.matrix.knot_of())
      if ((x.col(p) - ball.at).squaredNorm() < reach * reach) return true;
  }
  return false;
}

void iterate(const Model& m, LocalGlobalBuffers& b, Profile& prof) {
  const bool chebyshev = m.lg_chebyshev && m.lg_iterations > kPlainFirst;
  if (chebyshev && b.rho < 0.0) b.rho = measure_rho(m, b);
  b.x_prev = b.x;
  b.x_next = b.x;
  double omega = 1.0, last_change = std::numeric_limits<double>::infinity();
  int since = 0;  // plain iterations since Chebyshev (re)started
  for (int k = 0; k < m.lg_iterations; ++k) {
    iterate_once(m, b.x, b, b.x_next, true);
    ++prof.solver_iterations;
    if (chebyshev) {
      // Safeguard: an iteration whose plain update grows restarts the acceleration.
      const double change = (b.x_next - b.x).norm();
      if (change > last_change) since = 0;
      last_change = change;
    }
    if (chebyshev && since >= kPlainFirst && b.holds.empty()) {
      const double r2 = b.rho * b.rho;
      omega = since == kPlainFirst ? 2.0 / (2.0 - r2) : 4.0 / (4.0 - r2 * omega);
      b.x_next = omega * (kGamma * (b.x_next - b.x) + b.x - b.x_prev) + b.x_prev;
    }
    ++since;
    b.x_prev.swap(b.x);
    b.x.swap(b.x_next);
  }
}

// What a step fixes before it iterates: the other effects' forces, the
// matrix (factored when new), the right-hand side's fixed part, the start.
void begin_step(const Model& m, const State& s, double h, LocalGlobalBuffers& b, Profile& prof) {
  ++prof.derivative_evaluations;
  outside_forces(m, s, b.forces, prof);
  const LinearTerms terms = linear_terms(m);
  if (b.matrix.prepare(m, h, terms)) {
    per_spring_constants(m, terms, h, b);
    b.rho = -1.0;
  }
  fixed_rhs(m, s, h, terms.drag_n_s_m, b);
  b.x0 = &s.x;
  b.x = s.x;
}

}  // namespace

double local_global_rate(const Model& m, double h) {
  if (m.n_particles() == m.n_pinned()) return 0.0;
  const State s = initial_state(m);
  LocalGlobalBuffers b;
  Profile prof;
  begin_step(m, s, h, b, prof);
  return measure_rho(m, b);
}

int iterations_to_converge(double rho, double left) {
  if (!(rho > 0.0)) return 1;
  if (!(rho < 1.0)) return std::numeric_limits<int>::max();
  return std::max(1, static_cast<int>(std::ceil(std::log(left) / std::log(rho))));
}

void local_global(const Model& m, State& s, double h, LocalGlobalBuffers& b, Profile& prof) {
  begin_step(m, s, h, b, prof);
  // Where the balls will be, for holding the knots they press on.
  const Eigen::Index nb = m.has(Effect::kBallNet) ? s.bx.cols() : 0;
  b.balls.resize(static_cast<std::size_t>(nb));
  for (Eigen::Index i = 0; i < nb; ++i) {
    const Throw& t = m.throws[static_cast<std::size_t>(i)];
    b.balls[static_cast<std::size_t>(i)] = {s.bx.col(i) + h * (s.bv.col(i) + h * b.forces.bf.col(i) / t.mass_kg),
                                            s.bx.col(i), t.radius_m, t.mass_kg};
  }
  if (b.longest_edge_m < 0.0) b.longest_edge_m = longest_net_edge(m);
  b.choose_holds = true;
  b.holds.clear();
  b.start = &s;
  b.h = h;
  // The first guess: where the knots would coast to, unless a ball is near
  // the net; then where they are. Every plain iteration lowers the step's
  // objective g from its first guess, and where they are is a state the
  // balls allow, so g at the end is no more than at the step's start: a
  // short solve cannot gain energy through a contact it started inside.
  if (!balls_near(b, s.x))
    for (std::int32_t p : b.matrix.knot_of()) b.x.col(p) += h * s.v.col(p);
  iterate(m, b, prof);
  b.ball_impulse = hold_impulses(b.holds, static_cast<std::size_t>(nb), h);
  for (std::int32_t p : b.matrix.knot_of()) s.v.col(p) = (b.x.col(p) - s.x.col(p)) / h;
  s.x = b.x;
  // Balls: semi-implicit Euler with their forces from the step's start and the net's push.
  for (Eigen::Index i = 0; i < s.bx.cols(); ++i) {
    const Throw& t = m.throws[static_cast<std::size_t>(i)];
    s.bv.col(i) += h * b.forces.bf.col(i) / t.mass_kg;
    if (i < nb) s.bv.col(i) += b.ball_impulse.col(i) / t.mass_kg;
    s.bw.col(i) += h * b.forces.btau.col(i) / ball_inertia(t.mass_kg, t.radius_m);
  }
  s.bx += h * s.bv;
  rotate_orientations(s, h);
}

}  // namespace swish
