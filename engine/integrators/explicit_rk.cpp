#include "engine/integrators/explicit_rk.hpp"

#include <type_traits>

#include "engine/derivative.hpp"

namespace swish {

namespace {

// f(member) for each of the State's integrated arrays and the Rate's.
template <typename F>
void for_each_array(F f) {
  f(&State::x, &Rate::x);
  f(&State::v, &Rate::v);
  f(&State::bx, &Rate::bx);
  f(&State::bv, &Rate::bv);
  f(&State::bq, &Rate::bq);
  f(&State::bw, &Rate::bw);
}

// out = base + h sum_j a[j] k_j over the nonzero a[j], in one pass per array
// (one term: exactly add_scaled's sum).
void form_stage(const std::array<double, kMaxStages>& a, int terms, const State& base, double h, RkBuffers& b) {
  State& out = b.stage;
  out.t_s = base.t_s;
  out.steps = base.steps;
  int used = 0, last = -1;
  for (int j = 0; j < terms; ++j)
    if (a[static_cast<std::size_t>(j)] != 0.0) ++used, last = j;
  for_each_array([&](auto sm, auto rm) {
    if (used == 1) {
      out.*sm = base.*sm + (h * a[static_cast<std::size_t>(last)]) * (b.k[static_cast<std::size_t>(last)].*rm);
      return;
    }
    out.*sm = base.*sm;
    for (int j = 0; j < terms; ++j)
      if (a[static_cast<std::size_t>(j)] != 0.0)
        out.*sm += (h * a[static_cast<std::size_t>(j)]) * (b.k[static_cast<std::size_t>(j)].*rm);
  });
}

// s += w (weight_0 k_0 + weight_1 k_1 + ...) for one array, in one pass: per
// entry the sum left to right over the nonzero weights, then the update.
template <typename M>
void add_weighted(M& s, double w, const ButcherTableau& t, const std::array<const M*, kMaxStages>& k) {
  std::array<const double*, kMaxStages> kd{};
  std::array<double, kMaxStages> wt{};
  int terms = 0;
  for (int i = 0; i < t.stages; ++i) {
    const double wi = t.weight[static_cast<std::size_t>(i)];
    if (wi == 0.0) continue;
    kd[static_cast<std::size_t>(terms)] = k[static_cast<std::size_t>(i)]->data();
    wt[static_cast<std::size_t>(terms)] = wi;
    ++terms;
  }
  // Eigen's expressions, so that the pass is vectorised (as the sums were
  // before the tableau): a weight of 1 multiplies exactly.
  const auto K = [&](int i) { return Eigen::Map<const M>(kd[static_cast<std::size_t>(i)], s.rows(), s.cols()); };
  switch (terms) {
    case 1:
      s += w * (wt[0] * K(0));
      break;
    case 2:
      s += w * (wt[0] * K(0) + wt[1] * K(1));
      break;
    case 3:
      s += w * (wt[0] * K(0) + wt[1] * K(1) + wt[2] * K(2));
      break;
    case 4:
      s += w * (wt[0] * K(0) + wt[1] * K(1) + wt[2] * K(2) + wt[3] * K(3));
      break;
    default:
      break;
  }
}

}  // namespace

void explicit_rk(const ButcherTableau& t, const Model& m, State& s, double h, RkBuffers& b, Profile& profile) {
  for (int i = 0; i < t.stages; ++i) {
    const auto si = static_cast<std::size_t>(i);
    if (i == 0) {
      evaluate(m, s, b.k[0], b.forces, profile);
      continue;
    }
    form_stage(t.a[si], i, s, h, b);
    evaluate(m, b.stage, b.k[si], b.forces, profile);
  }
  // s += (h / denominator) (weight_0 k_0 + weight_1 k_1 + ...), zero weights left out.
  const double w = h / t.denominator;
  for_each_array([&](auto sm, auto rm) {
    using M = std::remove_reference_t<decltype(s.*sm)>;
    std::array<const M*, kMaxStages> k{};
    for (int i = 0; i < t.stages; ++i) k[static_cast<std::size_t>(i)] = &(b.k[static_cast<std::size_t>(i)].*rm);
    add_weighted(s.*sm, w, t, k);
  });
}

std::vector<double> stability_polynomial(const ButcherTableau& t) {
  // y = A^(k-1) 1, starting from the ones vector; r_k = b . y.
  const int n = t.stages;
  std::vector<double> r{1.0};
  std::array<double, kMaxStages> y{};
  for (int i = 0; i < n; ++i) y[static_cast<std::size_t>(i)] = 1.0;
  for (int k = 1; k <= n; ++k) {
    double bk = 0.0;
    for (int i = 0; i < n; ++i)
      bk += t.weight[static_cast<std::size_t>(i)] / t.denominator * y[static_cast<std::size_t>(i)];
    r.push_back(bk);
    std::array<double, kMaxStages> next{};
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < i; ++j)
        next[static_cast<std::size_t>(i)] +=
            t.a[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] * y[static_cast<std::size_t>(j)];
    y = next;
  }
  return r;
}

}  // namespace swish
