#pragma once
// The linearised system of an implicit step, A dv = rhs, as the solver
// (solvers/pcg.hpp) meets it: per knot its mass and drag on the diagonal,
// per spring a 3 x 3 block alpha u u^T + beta I in the Laplacian pattern,
// and the ball-net contacts held in the solve (contacts/implicit_holds.hpp)
// as stiff one-sided rows. The unknowns are the knots' velocity changes,
// then the balls' (3 x (n_particles + n_balls)).

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

#include "engine/contacts/contact_record.hpp"
#include "engine/model.hpp"

namespace swish {

// A spring's block alpha u u^T + beta I. Single precision halves what each
// CG iteration reads; vectors and sums stay double.
using BlockReal = float;
struct SpringBlock {
  BlockReal u[3];
  BlockReal alpha, beta;
};

struct ImplicitSystem {
  std::vector<SpringBlock> adj_block;  // the springs' blocks, per adjacency entry of the Model
  Eigen::Matrix3Xd rhs, dv;            // right-hand side and solution (3 x (n_particles + n_balls))
  // The warm start's history: the step before dv's solution, and the step
  // lengths the two were solved at (0: no solution to go on from).
  Eigen::Matrix3Xd dv_before;
  double h_dv = 0.0, h_before = 0.0;
  // Contact c adds C_c J_c^T J_c to the system, J_c v = n . (v_ball - sum_k
  // w_k v_k), and C_c J_c^T (target_c - J_c v0) to the right-hand side while
  // contact_on[c].
  std::vector<ContactRecord> contacts;
  std::vector<double> contact_c, contact_target;
  std::vector<std::uint8_t> contact_on;
  // Friction's reaction on the knots (contact_friction), a momentum per
  // knot (3 x n_particles), given through the system (reaction_through_system).
  Eigen::Matrix3Xd reaction;
  // Per unknown column (n_particles + n_balls), its contacts: entries (contact,
  // slot k, or -1 for the ball) at contact_entry[contact_start[p] .. contact_start[p + 1]).
  std::vector<std::int32_t> contact_start;
  std::vector<std::array<std::int32_t, 2>> contact_entry;
};

// (A x)_p = (m_p + h c_drag) x_p + sum over p's springs of A_s (x_p - x_o),
// o the spring's other end; own is x_p, other(o) gives x_o.
template <typename Other>
inline void apply_row(const Model& m, const ImplicitSystem& b, double diag, std::size_t p, const double* own,
                      Other other, double* y) {
  y[0] = diag * own[0];
  y[1] = diag * own[1];
  y[2] = diag * own[2];
  const auto e1 = static_cast<std::size_t>(m.adjacency_start[p + 1]);
  for (auto e = static_cast<std::size_t>(m.adjacency_start[p]); e < e1; ++e) {
    double xo[3];
    other(static_cast<std::size_t>(m.adjacency_other[e]), xo);
    const SpringBlock& a = b.adj_block[e];
    const double dx = own[0] - xo[0], dy = own[1] - xo[1], dz = own[2] - xo[2];
    const double u0 = a.u[0], u1 = a.u[1], u2 = a.u[2], be = a.beta;
    const double au = static_cast<double>(a.alpha) * (u0 * dx + u1 * dy + u2 * dz);
    y[0] += au * u0 + be * dx;
    y[1] += au * u1 + be * dy;
    y[2] += au * u2 + be * dz;
  }
}

// J_c x = n . (x_ball - sum_k w_k x_k) for contact c, column o of x read by read(o, out).
template <typename Read>
inline double contact_j(const ImplicitSystem& b, std::size_t c, std::size_t np, Read read) {
  const ContactRecord& ct = b.contacts[c];
  const double n0 = ct.normal.x(), n1 = ct.normal.y(), n2 = ct.normal.z();
  double x[3];
  read(np + static_cast<std::size_t>(ct.ball), x);
  double s = n0 * x[0] + n1 * x[1] + n2 * x[2];
  for (int k = 0; k < ct.n; ++k) {
    read(static_cast<std::size_t>(ct.knot[static_cast<std::size_t>(k)]), x);
    s -= ct.w[static_cast<std::size_t>(k)] * (n0 * x[0] + n1 * x[1] + n2 * x[2]);
  }
  return s;
}

// Adds row p's share of sum_c C_c J_c^T s_c (s_c = J_c x, given per contact).
inline void add_contact_rows(const ImplicitSystem& b, std::size_t p, const double* s_of, double* y) {
  for (auto e = static_cast<std::size_t>(b.contact_start[p]); e < static_cast<std::size_t>(b.contact_start[p + 1]);
       ++e) {
    const auto [c, k] = b.contact_entry[e];
    if (!b.contact_on[static_cast<std::size_t>(c)]) continue;
    const ContactRecord& ct = b.contacts[static_cast<std::size_t>(c)];
    const double coef =
        b.contact_c[static_cast<std::size_t>(c)] * s_of[c] * (k < 0 ? 1.0 : -ct.w[static_cast<std::size_t>(k)]);
    y[0] += coef * ct.normal.x();
    y[1] += coef * ct.normal.y();
    y[2] += coef * ct.normal.z();
  }
}

inline auto column_reader(const double* X) {
  return [X](std::size_t o, double* xo) {
    xo[0] = X[3 * o];
    xo[1] = X[3 * o + 1];
    xo[2] = X[3 * o + 2];
  };
}

}  // namespace swish
