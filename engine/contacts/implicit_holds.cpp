#include "engine/contacts/implicit_holds.hpp"

#include "engine/contacts/held_friction.hpp"
#include "engine/contacts/net_contacts.hpp"

namespace swish {

namespace {

// A contact's row is kappa times its effective mass: stiff enough that the
// ball's approach left after the solve is about a hundredth of what it was
// (what is left the collision stage takes out), soft enough that the CG
// needs tens of iterations more, not hundreds (kappa 1000: 3 times the
// iterations of 100 on the long rest).
constexpr double kContactStiffness = 100.0;
// Solves per step at most, while the set of contacts that push changes.
constexpr int kContactPasses = 3;
// A contact let go is taken back when the new velocities close it faster
// than its target by more than this.
constexpr double kBreakTolerance_m_s = 1e-4;

// The impulse contact c gave over the step, C_c (target_c - J_c v1), N s
// (positive: it pushed the ball off the net).
double contact_impulse(const ImplicitSystem& b, std::size_t c, const State& s) {
  const auto np = static_cast<std::size_t>(s.x.cols());
  const double* DV = b.dv.data();
  auto v1 = [&](std::size_t o, double* out) {
    for (int k = 0; k < 3; ++k)
      out[k] =
          DV[3 * o + k] + (o < np ? s.v(k, static_cast<Eigen::Index>(o)) : s.bv(k, static_cast<Eigen::Index>(o - np)));
  };
  return b.contact_c[c] * (b.contact_target[c] - contact_j(b, c, np, v1));
}

}  // namespace

void gather_contacts(const Model& m, const State& s, double h, const ForceBuffers& forces, double longest_edge_m,
                     ImplicitSystem& b, std::size_t n_all) {
  // The speeds the step would reach under its forces alone (explicitly): an
  // upper bound on how fast the net can close on a ball in the step.
  const Eigen::Matrix3Xd v_pred = s.v + h * forces.f * m.inv_mass.asDiagonal();
  Eigen::Matrix3Xd bv_pred = s.bv;
  for (Eigen::Index i = 0; i < s.bx.cols(); ++i)
    bv_pred.col(i) += h * forces.bf.col(i) / m.throws[static_cast<std::size_t>(i)].mass_kg;
  find_net_contacts(m, s, v_pred, bv_pred, h, longest_edge_m, b.contacts);
  const std::size_t nc = b.contacts.size();
  b.contact_c.resize(nc);
  b.contact_target.resize(nc);
  b.contact_on.assign(nc, 0);
  b.contact_start.assign(n_all + 1, 0);
  const auto np = static_cast<std::size_t>(m.n_particles());
  for (const ContactRecord& ct : b.contacts) {
    ++b.contact_start[np + static_cast<std::size_t>(ct.ball) + 1];
    for (int k = 0; k < ct.n; ++k)
      ++b.contact_start[static_cast<std::size_t>(ct.knot[static_cast<std::size_t>(k)]) + 1];
  }
  for (std::size_t p = 0; p < n_all; ++p) b.contact_start[p + 1] += b.contact_start[p];
  b.contact_entry.resize(static_cast<std::size_t>(b.contact_start[n_all]));
  std::vector<std::int32_t> fill(b.contact_start.begin(), b.contact_start.end() - 1);
  for (std::size_t c = 0; c < nc; ++c) {
    const ContactRecord& ct = b.contacts[c];
    const auto ci = static_cast<std::int32_t>(c);
    b.contact_entry[static_cast<std::size_t>(fill[np + static_cast<std::size_t>(ct.ball)]++)] = {ci, -1};
    double w_point = 0.0;
    for (int k = 0; k < ct.n; ++k) {
      const auto p = static_cast<std::size_t>(ct.knot[static_cast<std::size_t>(k)]);
      b.contact_entry[static_cast<std::size_t>(fill[p]++)] = {ci, k};
      const double w = ct.w[static_cast<std::size_t>(k)];
      w_point += w * w * m.inv_mass[static_cast<Eigen::Index>(p)];
    }
    b.contact_c[c] = kContactStiffness / (1.0 / m.throws[static_cast<std::size_t>(ct.ball)].mass_kg + w_point);
    // Sunk in: no deeper (the collision stage's impulses take the depth out;
    // a separating target on several rows of differing normals pushed the
    // ball sideways, off a symmetric net).
    b.contact_target[c] = ct.gap_m >= 0.0 ? -ct.gap_m / h : 0.0;
    if (!ct.active) continue;
    b.contact_on[c] = 1;
    // J v0 is minus the approach speed.
    const double push = b.contact_c[c] * (b.contact_target[c] + ct.approach_m_s);
    b.rhs.col(static_cast<Eigen::Index>(np) + ct.ball) += push * ct.normal;
    for (int k = 0; k < ct.n; ++k)
      b.rhs.col(ct.knot[static_cast<std::size_t>(k)]) -= push * ct.w[static_cast<std::size_t>(k)] * ct.normal;
  }
}

namespace {

// A ball no contact row holds is a row of its own, (m_b + h c_drag) dv = rhs:
// its exact answer replaces the CG's, which a loose tolerance leaves off by
// as much as it leaves the knots (a 5 kg ball on the peer net fell at 9.80 to
// 9.90 m/s^2 and gained 0.05 J in 0.3 s of flight).
void settle_free_balls(const Model& m, ImplicitSystem& b, double drag) {
  const auto np = static_cast<Eigen::Index>(m.n_particles());
  const Eigen::Index nb = b.rhs.cols() - np;
  std::vector<std::uint8_t> held(static_cast<std::size_t>(nb), 0);
  for (std::size_t c = 0; c < b.contacts.size(); ++c)
    if (b.contact_on[c]) held[static_cast<std::size_t>(b.contacts[c].ball)] = 1;
  for (Eigen::Index i = 0; i < nb; ++i)
    if (!held[static_cast<std::size_t>(i)])
      b.dv.col(np + i) = b.rhs.col(np + i) / ball_diag(m, static_cast<std::size_t>(i), drag);
}

}  // namespace

std::vector<double> solve_with_holds(const Model& m, const State& s, ImplicitSystem& b, PcgWorkspace& w, double drag,
                                     std::size_t n_all, Profile& prof) {
  const auto np = static_cast<Eigen::Index>(m.n_particles());
  const std::size_t nc = b.contacts.size();
  std::vector<double> impulse(nc, 0.0);
  auto toggle = [&](std::size_t c, bool on) {
    b.contact_on[c] = on ? 1 : 0;
    const ContactRecord& ct = b.contacts[c];
    const double push = (on ? 1.0 : -1.0) * b.contact_c[c] * (b.contact_target[c] + ct.approach_m_s);
    b.rhs.col(np + ct.ball) += push * ct.normal;
    for (int k = 0; k < ct.n; ++k)
      b.rhs.col(ct.knot[static_cast<std::size_t>(k)]) -= push * ct.w[static_cast<std::size_t>(k)] * ct.normal;
  };
  for (int pass = 0; pass < kContactPasses; ++pass) {
    // The contacts' rows change the diagonal blocks: rebuilt for each set.
    build_preconditioner(m, b, w, drag, n_all);
    solve_filtered(m, b, w, drag, prof);
    settle_free_balls(m, b, drag);
    int changed = 0;
    for (std::size_t c = 0; c < nc; ++c) {
      // The impulse the contact gives (on), or would need to give (off).
      impulse[c] = contact_impulse(b, c, s);
      const bool pushes = impulse[c] > 0.0;
      if (b.contact_on[c] && !pushes) {
        toggle(c, false);
        ++changed;
      } else if (!b.contact_on[c] && impulse[c] > kBreakTolerance_m_s * b.contact_c[c]) {
        toggle(c, true);
        ++changed;
      }
    }
    if (changed == 0) break;
  }
  return impulse;
}

bool contact_friction(const Model& m, State& s, ImplicitSystem& b, NetSupport& support,
                      const std::vector<double>& impulse) {
  if (!m.has(Effect::kBallSpin)) return false;
  std::vector<HeldContact> held;
  for (std::size_t c = 0; c < b.contacts.size(); ++c) {
    const ContactRecord& ct = b.contacts[c];
    if (!b.contact_on[c] || !(impulse[c] > 0.0)) continue;
    HeldContact h{ct.ball, ct.n, ct.knot, ct.w, ct.normal, impulse[c], 0.0};
    for (int k = 0; k < ct.n; ++k) {
      const auto i = static_cast<std::size_t>(k);
      h.mobility += ct.w[i] * (ct.w[i] * m.inv_mass[ct.knot[i]]);
    }
    held.push_back(h);
  }
  return held_friction(m, s, held, support, b.reaction);
}

void reaction_through_system(const Model& m, State& s, ImplicitSystem& b, PcgWorkspace& w, double drag, Profile& prof) {
  const auto np = static_cast<Eigen::Index>(m.n_particles());
  const Eigen::Index nb = b.rhs.cols() - np;
  Eigen::Matrix3Xd kept = b.dv;  // the step's solution: the next step's first guess starts from it
  b.dv.setZero(3, b.rhs.cols());
  // The step's right-hand side is spent: it becomes the reaction's (none on the balls).
  b.rhs.leftCols(np) = b.reaction;
  b.rhs.rightCols(nb).setZero();
  solve_filtered(m, b, w, drag, prof);
  s.v += b.dv.leftCols(np);
  s.bv += b.dv.rightCols(nb);
  b.dv.swap(kept);
}

}  // namespace swish
