#include "engine/contacts/global_holds.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/contacts/net_contacts.hpp"

namespace swish {

namespace {

// Cap on contacts a step holds (the collision stage answers any beyond).
constexpr std::size_t kMaxHolds = 512;
// Active-set rounds at most, and the overlap that still counts as inside.
constexpr int kRounds = 50;
constexpr double kGapTolerance_m = 1e-9;
constexpr double kRegularize = 1e-6;
// Projected Gauss-Seidel sweeps when the active set does not settle.
constexpr int kFallbackSweeps = 200;

// The complementarity problem by projected Gauss-Seidel from lambda = 0:
// lambda_k = max(0, lambda_k - (gap + W lambda)_k / W_kk) in turn. Slow to
// converge when one ball's compliance couples all its contacts, but every
// sweep lowers 1/2 lambda' W lambda + gap' lambda from 0, so what it gives
// cannot throw a ball; what it leaves inside, the collision stage answers.
void projected_gauss_seidel(const Eigen::MatrixXd& w, const Eigen::VectorXd& gap, Eigen::Ref<Eigen::VectorXd> lambda) {
  lambda.setZero();
  for (int sweep = 0; sweep < kFallbackSweeps; ++sweep)
    for (Eigen::Index k = 0; k < lambda.size(); ++k) {
      const double residual = gap[k] + w.col(k).dot(lambda);
      lambda[k] = std::max(0.0, lambda[k] - residual / w(k, k));
    }
}

const Eigen::VectorXd& column_of(const GlobalMatrix& a, std::int32_t row, GlobalHolds& h) {
  auto it = h.cache.find(row);
  if (it != h.cache.end()) return it->second;
  Eigen::VectorXd e = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(a.knot_of().size()));
  e[row] = 1.0;
  a.solve_one(e);
  return h.cache.emplace(row, std::move(e)).first->second;
}

}  // namespace

void choose_holds(const Model& m, const State& s, double step, double longest_m, const GlobalMatrix& a,
                  const Eigen::Matrix<double, Eigen::Dynamic, 3>& x_rows, const std::vector<HeldBall>& balls,
                  GlobalHolds& h) {
  if (h.cache_of != a.factorisations()) {
    h.cache.clear();
    h.cache_of = a.factorisations();
  }
  h.clear();
  // The speeds the net's own solve and the balls' coasting reach.
  const auto& row_of = a.row_of();
  Eigen::Matrix3Xd v_pred = Eigen::Matrix3Xd::Zero(3, s.x.cols());
  for (Eigen::Index p = 0; p < s.x.cols(); ++p) {
    const std::int32_t r = row_of[static_cast<std::size_t>(p)];
    if (r >= 0) v_pred.col(p) = (x_rows.row(r).transpose() - s.x.col(p)) / step;
  }
  Eigen::Matrix3Xd bv_pred(3, static_cast<Eigen::Index>(balls.size()));
  for (std::size_t i = 0; i < balls.size(); ++i)
    bv_pred.col(static_cast<Eigen::Index>(i)) = (balls[i].at - balls[i].from) / step;
  std::vector<ContactRecord> found;
  find_net_contacts(m, s, v_pred, bv_pred, step, longest_m, found);
  if (found.size() > kMaxHolds) {
    // Past the cap, the deepest are held and the collision stage answers the
    // rest. (Keeping the first found, knots, then strings, then cells by
    // index, left the last cells, one side of the ball, unheld: on a 128 x
    // 128 net at 1/30 s, 657 features in reach, the resting ball drifted off
    // centre and was thrown up at 0.6-1.4 m/s.)
    std::stable_sort(found.begin(), found.end(),
                     [](const ContactRecord& a2, const ContactRecord& b2) { return a2.gap_m < b2.gap_m; });
    found.resize(kMaxHolds);
  }
  // A cache grown past a few times the contacts is dropped (memory).
  if (h.cache.size() > 4 * kMaxHolds) h.cache.clear();
  for (const ContactRecord& c : found) {
    Hold hold;
    hold.ball = c.ball;
    hold.n = c.n;
    hold.normal = -c.normal;
    for (int k = 0; k < c.n; ++k) {
      const auto uk = static_cast<std::size_t>(k);
      hold.w[uk] = c.w[uk];
      hold.row[uk] = row_of[static_cast<std::size_t>(c.knot[uk])];
      if (hold.row[uk] >= 0)
        hold.column[uk] = &column_of(a, hold.row[uk], h);
      else
        hold.fixed += c.w[uk] * s.x.col(c.knot[uk]);
    }
    h.holds.push_back(hold);
  }
  h.lambda.assign(h.holds.size(), 0.0);
  const auto n = static_cast<Eigen::Index>(h.holds.size());
  h.w.resize(n, n);
  for (Eigen::Index k = 0; k < n; ++k)
    for (Eigen::Index j = 0; j <= k; ++j) {
      const Hold& hk = h.holds[static_cast<std::size_t>(k)];
      const Hold& hj = h.holds[static_cast<std::size_t>(j)];
      double g = hk.ball == hj.ball ? 1.0 / balls[static_cast<std::size_t>(hk.ball)].mass_kg : 0.0;
      for (int a2 = 0; a2 < hk.n; ++a2)
        for (int b2 = 0; b2 < hj.n; ++b2) {
          const auto ua = static_cast<std::size_t>(a2), ub = static_cast<std::size_t>(b2);
          if (hk.row[ua] >= 0 && hj.row[ub] >= 0) g += hk.w[ua] * hj.w[ub] * (*hj.column[ub])[hk.row[ua]];
        }
      h.w(k, j) = h.w(j, k) = g * hk.normal.dot(hj.normal);
    }
  // Features that share knots (a cell and its corners) make W singular: a
  // compliance of kRegularize times the mean diagonal keeps it definite.
  if (n > 0) h.w.diagonal().array() += kRegularize * h.w.diagonal().mean();
}

void apply_holds(const std::vector<HeldBall>& balls, GlobalHolds& h, Eigen::Matrix<double, Eigen::Dynamic, 3>& x_rows) {
  const auto n = static_cast<Eigen::Index>(h.holds.size());
  if (n == 0) return;
  // Gaps where the net's own solve put the points (lambda = 0).
  Eigen::VectorXd gap(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const Hold& hd = h.holds[static_cast<std::size_t>(k)];
    const HeldBall& b = balls[static_cast<std::size_t>(hd.ball)];
    Eigen::Vector3d p = hd.fixed;
    for (int a = 0; a < hd.n; ++a)
      if (hd.row[static_cast<std::size_t>(a)] >= 0)
        p += hd.w[static_cast<std::size_t>(a)] * x_rows.row(hd.row[static_cast<std::size_t>(a)]).transpose();
    gap[k] = hd.normal.dot(p - b.at) - b.radius_m;
  }
  // An active set from the last iteration's forces and the gaps now: solve
  // W_AA lambda_A = -gap_A, let go of contacts that pull, take in those
  // still inside, until neither changes (W is symmetric positive definite:
  // G o (N N^T) by Schur's product theorem, plus the balls' own terms).
  Eigen::Map<Eigen::VectorXd> lambda(h.lambda.data(), n);
  std::vector<std::uint8_t> active(static_cast<std::size_t>(n));
  for (Eigen::Index k = 0; k < n; ++k) active[static_cast<std::size_t>(k)] = lambda[k] > 0.0 || gap[k] < 0.0;
  std::vector<Eigen::Index> idx;
  bool settled = false;
  for (int round = 0; round < kRounds && !settled; ++round) {
    idx.clear();
    for (Eigen::Index k = 0; k < n; ++k)
      if (active[static_cast<std::size_t>(k)]) idx.push_back(k);
    lambda.setZero();
    if (!idx.empty()) {
      const auto na = static_cast<Eigen::Index>(idx.size());
      Eigen::MatrixXd waa(na, na);
      Eigen::VectorXd rhs(na);
      for (Eigen::Index a = 0; a < na; ++a) {
        rhs[a] = -gap[idx[static_cast<std::size_t>(a)]];
        for (Eigen::Index c = 0; c < na; ++c)
          waa(a, c) = h.w(idx[static_cast<std::size_t>(a)], idx[static_cast<std::size_t>(c)]);
      }
      const Eigen::VectorXd la = waa.ldlt().solve(rhs);
      for (Eigen::Index a = 0; a < na; ++a) lambda[idx[static_cast<std::size_t>(a)]] = la[a];
    }
    bool changed = false;
    for (Eigen::Index k = 0; k < n; ++k)
      if (active[static_cast<std::size_t>(k)] && lambda[k] < 0.0) {
        active[static_cast<std::size_t>(k)] = 0;
        changed = true;
      }
    if (changed) continue;
    const Eigen::VectorXd now = gap + h.w * lambda;
    for (Eigen::Index k = 0; k < n; ++k)
      if (!active[static_cast<std::size_t>(k)] && now[k] < -kGapTolerance_m) {
        active[static_cast<std::size_t>(k)] = 1;
        changed = true;
      }
    settled = !changed;
  }
  // An active set still changing after kRounds leaves a solve of the wrong
  // set: clamping its negative forces to zero left the others unbalanced
  // (30 balls in the basket at 1/60 s, one iteration: 131 holds, lambda
  // from -1.6 to 2.4, a ball thrown at 243 m/s). Then the slow safe method.
  if (!settled) projected_gauss_seidel(h.w, gap, lambda);
  for (Eigen::Index j = 0; j < n; ++j) {
    if (lambda[j] == 0.0) continue;
    const Hold& hd = h.holds[static_cast<std::size_t>(j)];
    for (int a = 0; a < hd.n; ++a)
      if (hd.row[static_cast<std::size_t>(a)] >= 0)
        x_rows.noalias() += *hd.column[static_cast<std::size_t>(a)] *
                            (hd.w[static_cast<std::size_t>(a)] * lambda[j] * hd.normal).transpose();
  }
}

Eigen::Matrix3Xd held_ball_centres(const std::vector<HeldBall>& balls, const GlobalHolds& h) {
  Eigen::Matrix3Xd c(3, static_cast<Eigen::Index>(balls.size()));
  for (std::size_t i = 0; i < balls.size(); ++i) c.col(static_cast<Eigen::Index>(i)) = balls[i].at;
  for (std::size_t k = 0; k < h.holds.size(); ++k) {
    const Hold& hd = h.holds[k];
    c.col(hd.ball) -= (h.lambda[k] / balls[static_cast<std::size_t>(hd.ball)].mass_kg) * hd.normal;
  }
  return c;
}

double least_hold_gap(const std::vector<HeldBall>& balls, const GlobalHolds& h,
                      const Eigen::Matrix<double, Eigen::Dynamic, 3>& x_rows, const Eigen::Matrix3Xd& centres) {
  double least = std::numeric_limits<double>::infinity();
  for (const Hold& hd : h.holds) {
    Eigen::Vector3d p = hd.fixed;
    for (int a = 0; a < hd.n; ++a)
      if (hd.row[static_cast<std::size_t>(a)] >= 0)
        p += hd.w[static_cast<std::size_t>(a)] * x_rows.row(hd.row[static_cast<std::size_t>(a)]).transpose();
    least =
        std::min(least, hd.normal.dot(p - centres.col(hd.ball)) - balls[static_cast<std::size_t>(hd.ball)].radius_m);
  }
  return least;
}

Eigen::Matrix3Xd hold_impulses(const GlobalHolds& h, std::size_t n_balls, double step) {
  Eigen::Matrix3Xd out = Eigen::Matrix3Xd::Zero(3, static_cast<Eigen::Index>(n_balls));
  // lambda is the force times h^2: the impulse over the step is lambda / h.
  for (std::size_t k = 0; k < h.holds.size(); ++k) out.col(h.holds[k].ball) -= (h.lambda[k] / step) * h.holds[k].normal;
  return out;
}

}  // namespace swish
