// The local-global step: see local_global.hpp.

#include "engine/integrators/local_global.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/contacts/held_friction.hpp"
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
Eigen::Vector3d rhs_at(const Model& m, const Eigen::Matrix3Xd& x, const LocalGlobalBuffers& b, std::int32_t p,
                       double* energy = nullptr) {
  const Eigen::Matrix3Xd& x0 = *b.x0;
  const Eigen::Vector3d xp = x.col(p), xp0 = x0.col(p);
  Eigen::Vector3d acc = b.base.col(p);
  double e = 0.0;
  const auto& row_of = b.matrix.row_of();
  for (auto a = static_cast<std::size_t>(m.adjacency_start[static_cast<std::size_t>(p)]);
       a < static_cast<std::size_t>(m.adjacency_start[static_cast<std::size_t>(p) + 1]); ++a) {
    const auto k = static_cast<std::size_t>(m.adjacency[a] >> 1);
    const std::int32_t o = m.adjacency_other[a];
    const Eigen::Vector3d d = xp - x.col(o);
    const double l = d.norm();
    if (!(l > 0.0)) continue;
    acc += (b.h2ks[k] * b.rest[k] / l) * d;
    const double hkd = b.hkd[k];
    const Eigen::Vector3d u = d / l, w = d - (xp0 - x0.col(o));
    if (energy) {
      // A spring between two free knots is met from both: half from each.
      const double share = row_of[static_cast<std::size_t>(o)] < 0 ? 1.0 : 0.5;
      const double along = u.dot(w);
      e += share * 0.5 * (b.h2ks[k] * (l - b.rest[k]) * (l - b.rest[k]) + hkd * along * along);
    }
    if (hkd == 0.0) continue;
    acc += hkd * (w - u.dot(w) * u);
  }
  if (energy) {
    // The knot's own part: 1/2 m |x - y|^2 + 1/2 h c |x - x_n|^2 - h^2 x . (f + c v_n), y = x_n + h v_n.
    const Eigen::Vector3d vp0 = b.v0->col(p);
    const double c = b.drag;
    *energy = e + 0.5 * m.mass_kg[p] * (xp - xp0 - b.h * vp0).squaredNorm() + 0.5 * b.h * c * (xp - xp0).squaredNorm() -
              b.h * b.h * xp.dot(b.forces.f.col(p) + c * vp0);
  }
  return acc;
}

// One plain local-global iteration from x: the local step fused into the
// right-hand side, then the global solve. Writes the free knots of out; its
// pinned knots must already be where they stay. With `energy`, returns the
// step's objective at x (its local step optimal; Anderson's safeguard).
double iterate_once(const Model& m, const Eigen::Matrix3Xd& x, LocalGlobalBuffers& b, Eigen::Matrix3Xd& out,
                    bool hold = false, bool energy = false) {
  const auto& knot_of = b.matrix.knot_of();
  b.rhs.resize(static_cast<Eigen::Index>(knot_of.size()), 3);
  if (energy) b.energy_row.resize(knot_of.size());
  parallel_for(
      knot_of.size(),
      [&](std::size_t begin, std::size_t end) {
        for (std::size_t r = begin; r < end; ++r)
          b.rhs.row(static_cast<Eigen::Index>(r)) =
              rhs_at(m, x, b, knot_of[r], energy ? &b.energy_row[r] : nullptr).transpose();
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
  double total = 0.0;
  if (energy)
    for (double e : b.energy_row) total += e;
  return total;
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

// The most any knot moved from a to b (both n_free x 3, or 3 x n).
template <typename A, typename B>
double largest_move(const A& a, const B& b) {
  return (a - b).template lpNorm<Eigen::Infinity>();
}

// Whether an iterate whose plain update moved no knot further than `move`
// is within the tolerance of the step's solution: for a contraction at rate
// rho, |x - x*| <= |G(x) - x| / (1 - rho), so the update must be below
// tolerance (1 - rho). A small update alone says little where rho is near 1
// (a stiff net at a large step: 0.998 on the peer net at 1/60 s), where
// each plain iteration moves the knots a little however far they are.
bool within_tolerance(const Model& m, const LocalGlobalBuffers& b, double move) {
  return m.lg_tolerance_m > 0.0 && move <= m.lg_tolerance_m * (1.0 - std::max(0.0, b.rho));
}

// Plain iterations, or Chebyshev's (Wang 2015) in steps that hold no ball,
// until an iteration moves no knot by the tolerance or the cap is reached.
void iterate_chebyshev(const Model& m, LocalGlobalBuffers& b, Profile& prof) {
  const bool chebyshev = m.lg_chebyshev && m.lg_iterations > kPlainFirst;
  if (chebyshev && b.rho < 0.0) b.rho = measure_rho(m, b);
  b.x_prev = b.x;
  b.x_next = b.x;
  double omega = 1.0, last_change = std::numeric_limits<double>::infinity();
  int since = 0;  // plain iterations since Chebyshev (re)started
  for (int k = 0; k < m.lg_iterations; ++k) {
    iterate_once(m, b.x, b, b.x_next, true);
    ++prof.solver_iterations;
    const bool done = within_tolerance(m, b, largest_move(b.x_next, b.x));
    if (chebyshev && !done) {
      // Safeguard: an iteration whose plain update grows restarts the acceleration.
      const double change = (b.x_next - b.x).norm();
      if (change > last_change) since = 0;
      last_change = change;
    }
    if (chebyshev && !done && since >= kPlainFirst && b.holds.empty()) {
      const double r2 = b.rho * b.rho;
      omega = since == kPlainFirst ? 2.0 / (2.0 - r2) : 4.0 / (4.0 - r2 * omega);
      b.x_next = omega * (kGamma * (b.x_next - b.x) + b.x - b.x_prev) + b.x_prev;
    }
    ++since;
    b.x_prev.swap(b.x);
    b.x.swap(b.x_next);
    if (done) break;
  }
}

using Rows = Eigen::Matrix<double, Eigen::Dynamic, 3>;

// Anderson acceleration of a fixed-point map G (type II: Walker and Ni 2011):
// from the last few iterates' images g_i = G(x_i) and residuals f_i = g_i - x_i,
// the next iterate g - dG theta, theta the least-squares fit of f by dF.
class Anderson {
 public:
  explicit Anderson(int window) : window_(window) {}
  void reset() {
    filled_ = 0;
    have_last_ = false;
  }
  // The next iterate from the accepted one's image g and residual f.
  void next(const Rows& g, const Rows& f, Rows& x) {
    const Eigen::Index n = g.size();
    if (dg_.rows() != n) {
      dg_.resize(n, window_);
      df_.resize(n, window_);
    }
    const Eigen::Map<const Eigen::VectorXd> gv(g.data(), n), fv(f.data(), n);
    if (have_last_) {
      const int slot = filled_ % window_;
      dg_.col(slot) = gv - last_g_;
      df_.col(slot) = fv - last_f_;
      ++filled_;
    }
    last_g_ = gv;
    last_f_ = fv;
    have_last_ = true;
    x = g;
    const int k = std::min(filled_, window_);
    if (k == 0) return;
    const Eigen::VectorXd theta = df_.leftCols(k).colPivHouseholderQr().solve(fv);
    Eigen::Map<Eigen::VectorXd>(x.data(), n) -= dg_.leftCols(k) * theta;
  }

 private:
  int window_;
  int filled_ = 0;
  bool have_last_ = false;
  Eigen::MatrixXd dg_, df_;
  Eigen::VectorXd last_g_, last_f_;
};

// The free knots' rows of x (n_free x 3), and back.
void gather(const LocalGlobalBuffers& b, const Eigen::Matrix3Xd& x, Rows& out) {
  const auto& knot_of = b.matrix.knot_of();
  out.resize(static_cast<Eigen::Index>(knot_of.size()), 3);
  for (std::size_t r = 0; r < knot_of.size(); ++r)
    out.row(static_cast<Eigen::Index>(r)) = x.col(knot_of[r]).transpose();
}

// A merit within this fraction of the last is rounding's, not a rise: close
// to the solution the merit's changes fall below its sum's rounding, and
// taking them as rises restarted the acceleration every other iteration.
constexpr double kMeritRounding = 64.0 * std::numeric_limits<double>::epsilon();

// Where the iterates may let a held point into its ball (m): the accelerated
// iterate's gaps are checked against it, as the holds' solve leaves them.
constexpr double kHeldGapSlack_m = 1e-4;

// Writes the free knots' rows (the first n_free of rows) into x; its pinned knots stay.
void scatter_knots(const LocalGlobalBuffers& b, const Rows& rows, Eigen::Matrix3Xd& x) {
  const auto& knot_of = b.matrix.knot_of();
  for (std::size_t r = 0; r < knot_of.size(); ++r)
    x.col(knot_of[r]) = rows.row(static_cast<Eigen::Index>(r)).transpose();
}

// G at the iterate x (its knots in b.x_next): writes the image into g (the
// global solve's rows and the held balls' centres) and returns the merit
// at x: the step's objective plus the balls' 1/2 m_b |c - c_coast|^2 at the
// centres x carries (where the plain iteration with holds descends).
double evaluate(const Model& m, LocalGlobalBuffers& b, const Rows& x, Rows& g, std::size_t nb) {
  const auto nf = static_cast<Eigen::Index>(b.matrix.knot_of().size());
  scatter_knots(b, x, b.x_next);
  double merit = iterate_once(m, b.x_next, b, b.x_next, true, true);
  if (x.rows() > nf)
    for (std::size_t i = 0; i < nb; ++i)
      merit += 0.5 * b.balls[i].mass_kg *
               (x.row(nf + static_cast<Eigen::Index>(i)).transpose() - b.balls[i].at).squaredNorm();
  g.resize(nf + static_cast<Eigen::Index>(b.holds.empty() ? 0 : nb), 3);
  g.topRows(nf) = b.rhs;
  if (!b.holds.empty()) g.bottomRows(static_cast<Eigen::Index>(nb)) = held_ball_centres(b.balls, b.holds).transpose();
  return merit;
}

// Anderson-accelerated iterations with Peng et al.'s (2018) safeguard: an
// accelerated iterate is taken only where the merit is lower than at the
// iterate it came from (and, holding balls, no held point is inside its
// ball); otherwise the plain image is, and the history restarts. Plain
// iterations descend the merit, so the step's objective at the end is no
// more than its first guess's. The step ends on a plain image G(x): the
// holds' forces are those of that last solve.
void iterate_anderson(const Model& m, LocalGlobalBuffers& b, Profile& prof) {
  const std::size_t nb = b.balls.size();
  const auto nf = static_cast<Eigen::Index>(b.matrix.knot_of().size());
  Anderson aa(m.lg_anderson);
  Rows x, g, trial, g_trial;
  gather(b, b.x, x);
  b.x_next = b.x;
  // The first guess carries no ball: its merit is the net's alone, and the
  // first image (the plain step) is taken whatever it is.
  evaluate(m, b, x, g, nb);
  double merit = std::numeric_limits<double>::infinity();
  if (g.rows() > nf) x.conservativeResize(g.rows(), 3), x.bottomRows(g.rows() - nf) = g.bottomRows(g.rows() - nf);
  int evaluations = 1;
  const auto converged = [&] { return within_tolerance(m, b, largest_move(g.topRows(nf), x.topRows(nf))); };
  while (evaluations < m.lg_iterations && !converged()) {
    aa.next(g, g - x, trial);
    const bool inside =
        trial.rows() > nf && least_hold_gap(b.balls, b.holds, trial.topRows(nf),
                                            trial.bottomRows(trial.rows() - nf).transpose()) < -kHeldGapSlack_m;
    if (!inside) {
      const double e = evaluate(m, b, trial, g_trial, nb);
      ++evaluations;
      if (e <= merit + kMeritRounding * std::abs(merit)) {
        x.swap(trial);
        g.swap(g_trial);
        merit = e;
        continue;
      }
    }
    // Rejected: on from the plain image, the history restarted.
    aa.reset();
    x = g;
    merit = evaluate(m, b, x, g, nb);
    ++evaluations;
  }
  prof.solver_iterations += evaluations;
  scatter_knots(b, g, b.x);
}

void iterate(const Model& m, LocalGlobalBuffers& b, Profile& prof) {
  if (m.lg_tolerance_m > 0.0 && b.rho < 0.0) b.rho = measure_rho(m, b);
  if (m.lg_anderson > 0)
    iterate_anderson(m, b, prof);
  else
    iterate_chebyshev(m, b, prof);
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
  b.v0 = &s.v;
  b.h = h;
  b.drag = terms.drag_n_s_m;
  b.x = s.x;
}

// Friction at the holds that pushed (held_friction.hpp), after the step:
// the balls take their side; the net's goes through A, as the holds' own
// forces do: an impulse J on a free knot's row r changes every free knot's
// velocity by A^-1 e_r J (the holds' cached columns) and its place by h
// times that. The point's mobility along the surface is its weights
// through those columns, sum w_i w_l (A^-1)_(r_i r_l).
void hold_friction(const Model& m, State& s, double h, LocalGlobalBuffers& b) {
  const GlobalHolds& g = b.holds;
  const std::vector<std::int32_t>& knot_of = b.matrix.knot_of();
  std::vector<HeldContact> held;
  for (std::size_t k = 0; k < g.holds.size(); ++k) {
    const Hold& hd = g.holds[k];
    HeldContact c;
    c.ball = hd.ball;
    c.normal = -hd.normal;  // from the point towards the ball
    c.impulse = g.lambda[k] / h;
    c.n = 0;
    if (!(c.impulse > 0.0)) continue;
    for (int i = 0; i < hd.n; ++i) {
      const auto a = static_cast<std::size_t>(i);
      if (hd.row[a] < 0) continue;  // pinned: it does not move
      c.knot[static_cast<std::size_t>(c.n)] = knot_of[static_cast<std::size_t>(hd.row[a])];
      c.w[static_cast<std::size_t>(c.n)] = hd.w[a];
      ++c.n;
      for (int l = 0; l < hd.n; ++l) {
        const auto e = static_cast<std::size_t>(l);
        if (hd.row[e] >= 0) c.mobility += hd.w[a] * hd.w[e] * hd.column[a]->coeff(hd.row[e]);
      }
    }
    held.push_back(c);
  }
  if (!held_friction(m, s, held, b.support, b.reaction)) return;
  Eigen::Matrix<double, Eigen::Dynamic, 3> dv =
      Eigen::Matrix<double, Eigen::Dynamic, 3>::Zero(static_cast<Eigen::Index>(knot_of.size()), 3);
  std::vector<std::uint8_t> done(knot_of.size(), 0);
  for (const Hold& hd : g.holds)
    for (int i = 0; i < hd.n; ++i) {
      const std::int32_t r = hd.row[static_cast<std::size_t>(i)];
      if (r < 0 || done[static_cast<std::size_t>(r)]) continue;
      done[static_cast<std::size_t>(r)] = 1;
      const Eigen::Vector3d j = b.reaction.col(knot_of[static_cast<std::size_t>(r)]);
      if (j.squaredNorm() > 0.0) dv.noalias() += *hd.column[static_cast<std::size_t>(i)] * j.transpose();
    }
  for (std::size_t r = 0; r < knot_of.size(); ++r) {
    const std::int32_t p = knot_of[r];
    const Eigen::Vector3d d = dv.row(static_cast<Eigen::Index>(r)).transpose();
    s.v.col(p) += d;
    s.x.col(p) += h * d;
  }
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
  if (!b.holds.empty()) hold_friction(m, s, h, b);
  s.bx += h * s.bv;
  rotate_orientations(s, h);
}

}  // namespace swish
