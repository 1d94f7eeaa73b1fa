#pragma once
// Baraff & Witkin's filtered preconditioned conjugate gradients over an
// implicit step's system (implicit_system.hpp): pinned knots filtered out,
// block-Jacobi preconditioned, run as one team of threads with every
// reduction summed in a fixed order (the same result at any thread count).

#include <Eigen/Core>
#include <array>
#include <vector>

#include "engine/model.hpp"
#include "engine/profile.hpp"
#include "engine/solvers/implicit_system.hpp"

namespace swish {

// The solver's vectors and partial sums, reused across solves.
struct PcgWorkspace {
  Eigen::Matrix3Xd r, z, p, p_next, q;         // 3 x (n_particles + n_balls)
  std::vector<std::array<double, 6>> precond;  // block-Jacobi inverse per column (xx yy zz xy xz yz)
  std::vector<double> partial_pq;              // per block partial p.q
  std::vector<std::array<double, 2>> partial;  // per block partial r.z and r.r
  std::vector<double> contact_s;               // per team part, per contact: J_c of the direction
};

// The diagonal's mass of ball `ball` plus the drag term h c, kg.
inline double ball_diag(const Model& m, std::size_t ball, double drag) { return m.throws[ball].mass_kg + drag; }

// Builds the block-Jacobi preconditioner for the system as it stands (its
// contacts' rows included); `drag` is h c on every diagonal.
void build_preconditioner(const Model& m, const ImplicitSystem& b, PcgWorkspace& w, double drag, std::size_t n_all);

// Solves b.dv from b.rhs to m.cg_tolerance (at most m.cg_max_iterations),
// warm-started from the last b.dv scaled; counts the iterations.
void solve_filtered(const Model& m, ImplicitSystem& b, PcgWorkspace& w, double drag, Profile& prof);

}  // namespace swish
