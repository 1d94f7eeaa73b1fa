#include "engine/state.hpp"

#include <cstring>

namespace swish {

void Rate::resize_like(const State& s) {
  x.resize(3, s.x.cols());
  v.resize(3, s.x.cols());
  bx.resize(3, s.bx.cols());
  bv.resize(3, s.bx.cols());
  bw.resize(3, s.bx.cols());
  bq.resize(4, s.bx.cols());
}

State initial_state(const Model& model) {
  State s;
  s.x = model.rest_position_m;
  s.v =
      model.start_velocity_m_s.cols() == s.x.cols() ? model.start_velocity_m_s : Eigen::Matrix3Xd::Zero(3, s.x.cols());
  s.bx.resize(3, 0);
  s.bv.resize(3, 0);
  s.bq.resize(4, 0);
  s.bw.resize(3, 0);
  return s;
}

void add_scaled(State& out, const State& base, double h, const Rate& k) {
  out.t_s = base.t_s;
  out.steps = base.steps;
  out.x = base.x + h * k.x;
  out.v = base.v + h * k.v;
  out.bx = base.bx + h * k.bx;
  out.bv = base.bv + h * k.bv;
  out.bq = base.bq + h * k.bq;
  out.bw = base.bw + h * k.bw;
}

namespace {
template <typename M>
void append_column(M& m, const typename M::ColXpr::PlainObject& c) {
  m.conservativeResize(Eigen::NoChange, m.cols() + 1);
  m.col(m.cols() - 1) = c;
}
}  // namespace

void spawn_ball(const Model& model, State& state) {
  const Throw& t = model.throws[static_cast<std::size_t>(state.n_balls())];
  append_column(state.bx, t.position_m);
  append_column(state.bv, t.velocity_m_s);
  append_column(state.bw, t.spin_rad_s);
  append_column(state.bq, Eigen::Vector4d(1.0, 0.0, 0.0, 0.0));
}

void rotate_orientations(State& state, double h) {
  for (Eigen::Index b = 0; b < state.bq.cols(); ++b)
    state.bq.col(b) += h * quaternion_rate(state.bq.col(b), state.bw.col(b));
}

void normalize_orientations(State& state) {
  for (Eigen::Index b = 0; b < state.bq.cols(); ++b) state.bq.col(b).normalize();
}

namespace {
struct Fnv {
  std::uint64_t h = 1469598103934665603ull;
  void bytes(const void* p, std::size_t n) {
    const auto* c = static_cast<const unsigned char*>(p);
    for (std::size_t k = 0; k < n; ++k) {
      h ^= c[k];
      h *= 1099511628211ull;
    }
  }
  template <typename M>
  void matrix(const M& m) {
    const std::int64_t cols = m.cols();
    bytes(&cols, sizeof cols);
    bytes(m.data(), sizeof(double) * static_cast<std::size_t>(m.size()));
  }
};
}  // namespace

std::uint64_t state_hash(const State& s) {
  Fnv f;
  f.bytes(&s.t_s, sizeof s.t_s);
  f.matrix(s.x);
  f.matrix(s.v);
  f.matrix(s.bx);
  f.matrix(s.bv);
  f.matrix(s.bq);
  f.matrix(s.bw);
  return f.h;
}

}  // namespace swish
