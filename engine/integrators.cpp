#include "engine/integrators.hpp"

namespace swish {

namespace {

void explicit_euler(const Model& m, State& s, double h, IntegratorBuffers& b, Profile& prof) {
  evaluate(m, s, b.k1, b.forces, prof);
  add_scaled(s, s, h, b.k1);
}

// Semi-implicit Euler: velocities first from the old state's forces, then
// positions (and orientations) from the new velocities.
void symplectic_euler(const Model& m, State& s, double h, IntegratorBuffers& b, Profile& prof) {
  evaluate(m, s, b.k1, b.forces, prof);
  s.v += h * b.k1.v;
  s.bv += h * b.k1.bv;
  s.bw += h * b.k1.bw;
  s.x += h * s.v;
  s.bx += h * s.bv;
  rotate_orientations(s, h);
}

void midpoint(const Model& m, State& s, double h, IntegratorBuffers& b, Profile& prof) {
  evaluate(m, s, b.k1, b.forces, prof);
  add_scaled(b.stage, s, 0.5 * h, b.k1);
  evaluate(m, b.stage, b.k2, b.forces, prof);
  add_scaled(s, s, h, b.k2);
}

// Classical RK4 (Butcher tableau 0, 1/2, 1/2, 1; weights 1/6, 1/3, 1/3, 1/6),
// forces re-evaluated at every stage.
void rk4(const Model& m, State& s, double h, IntegratorBuffers& b, Profile& prof) {
  evaluate(m, s, b.k1, b.forces, prof);
  add_scaled(b.stage, s, 0.5 * h, b.k1);
  evaluate(m, b.stage, b.k2, b.forces, prof);
  add_scaled(b.stage, s, 0.5 * h, b.k2);
  evaluate(m, b.stage, b.k3, b.forces, prof);
  add_scaled(b.stage, s, h, b.k3);
  evaluate(m, b.stage, b.k4, b.forces, prof);
  const double w = h / 6.0;
  s.x += w * (b.k1.x + 2.0 * b.k2.x + 2.0 * b.k3.x + b.k4.x);
  s.v += w * (b.k1.v + 2.0 * b.k2.v + 2.0 * b.k3.v + b.k4.v);
  s.bx += w * (b.k1.bx + 2.0 * b.k2.bx + 2.0 * b.k3.bx + b.k4.bx);
  s.bv += w * (b.k1.bv + 2.0 * b.k2.bv + 2.0 * b.k3.bv + b.k4.bv);
  s.bq += w * (b.k1.bq + 2.0 * b.k2.bq + 2.0 * b.k3.bq + b.k4.bq);
  s.bw += w * (b.k1.bw + 2.0 * b.k2.bw + 2.0 * b.k3.bw + b.k4.bw);
}

}  // namespace

void integrate(Integrator integrator, const Model& m, State& s, double h, IntegratorBuffers& b,
               Profile& prof) {
  switch (integrator) {
    case Integrator::kExplicitEuler: explicit_euler(m, s, h, b, prof); break;
    case Integrator::kSymplecticEuler: symplectic_euler(m, s, h, b, prof); break;
    case Integrator::kMidpoint: midpoint(m, s, h, b, prof); break;
    case Integrator::kRK4: rk4(m, s, h, b, prof); break;
    case Integrator::kImplicitEuler: implicit_euler(m, s, h, b, prof); break;
    case Integrator::kCount: break;
  }
  if (s.bq.cols() > 0) normalize_orientations(s);
}

}  // namespace swish
