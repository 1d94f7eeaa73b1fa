#include "engine/integrators/integrators.hpp"

#include "engine/derivative.hpp"
#include "engine/parallel.hpp"

namespace swish {

namespace {

// Semi-implicit Euler: velocities first from the old state's forces, then
// positions (and orientations) from the new velocities.
void symplectic_euler(const Model& m, State& s, double h, RkBuffers& b, Profile& prof) {
  evaluate(m, s, b.k[0], b.forces, prof);
  const Eigen::Matrix3Xd& a = b.k[0].v;
  parallel_for(
      static_cast<std::size_t>(s.x.cols()),
      [&](std::size_t begin, std::size_t end) {
        const auto i = static_cast<Eigen::Index>(begin), n = static_cast<Eigen::Index>(end - begin);
        s.v.middleCols(i, n) += h * a.middleCols(i, n);
        s.x.middleCols(i, n) += h * s.v.middleCols(i, n);
      },
      knot_grain(m));
  s.bv += h * b.k[0].bv;
  s.bw += h * b.k[0].bw;
  s.bx += h * s.bv;
  rotate_orientations(s, h);
}

}  // namespace

void integrate(Integrator integrator, const Model& m, State& s, double h, IntegratorBuffers& b, Profile& prof) {
  const IntegratorInfo info = integrator_info(integrator);
  switch (info.kind) {
    case IntegratorKind::kExplicitRK:
      explicit_rk(*info.tableau, m, s, h, b.rk, prof);
      break;
    case IntegratorKind::kSymplecticEuler:
      symplectic_euler(m, s, h, b.rk, prof);
      break;
    case IntegratorKind::kImplicitEuler:
      implicit_euler(m, s, h, b.implicit, prof);
      break;
    case IntegratorKind::kLocalGlobal:
      local_global(m, s, h, b.local_global, prof);
      break;
  }
  if (s.bq.cols() > 0) normalize_orientations(s);
}

}  // namespace swish
