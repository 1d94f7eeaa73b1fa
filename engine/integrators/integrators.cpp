#include "engine/integrators/integrators.hpp"

#include "engine/derivative.hpp"

namespace swish {

namespace {

// Semi-implicit Euler: velocities first from the old state's forces, then
// positions (and orientations) from the new velocities.
void symplectic_euler(const Model& m, State& s, double h, RkBuffers& b, Profile& prof) {
  evaluate(m, s, b.k[0], b.forces, prof);
  s.v += h * b.k[0].v;
  s.bv += h * b.k[0].bv;
  s.bw += h * b.k[0].bw;
  s.x += h * s.v;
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
