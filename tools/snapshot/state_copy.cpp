#include "tools/snapshot/state_copy.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <iterator>
#include <sstream>
#include <stdexcept>

#include "io/text_io.hpp"

namespace swish::snapshot {

static_assert(std::endian::native == std::endian::little, "state files are written little-endian as in memory");

namespace {

constexpr char kMagic[8] = {'S', 'W', 'S', 'T', 'A', 'T', 'E', '1'};

template <class T>
void put(std::vector<char>& out, const T& v) {
  const char* p = reinterpret_cast<const char*>(&v);
  out.insert(out.end(), p, p + sizeof v);
}

template <class M>
void put_matrix(std::vector<char>& out, const M& m) {
  const char* p = reinterpret_cast<const char*>(m.data());
  out.insert(out.end(), p, p + sizeof(double) * static_cast<std::size_t>(m.size()));
}

}  // namespace

StateCopy copy_of(const State& s) { return {s.t_s, s.x, s.bx, s.bq}; }

State drawable_state(const StateCopy& c) {
  State s;
  s.t_s = c.t_s;
  s.x = c.knots;
  s.v = Eigen::Matrix3Xd::Zero(3, c.knots.cols());
  s.bx = c.balls;
  s.bv = Eigen::Matrix3Xd::Zero(3, c.balls.cols());
  s.bq = c.orientations;
  s.bw = Eigen::Matrix3Xd::Zero(3, c.balls.cols());
  return s;
}

std::vector<char> encode_state_copy(const StateCopy& c) {
  std::vector<char> out(std::begin(kMagic), std::end(kMagic));
  put(out, static_cast<std::uint32_t>(c.knots.cols()));
  put(out, static_cast<std::uint32_t>(c.balls.cols()));
  put(out, c.t_s);
  put_matrix(out, c.knots);
  put_matrix(out, c.balls);
  put_matrix(out, c.orientations);
  return out;
}

void write_state_copy(const std::string& path, const StateCopy& c) {
  const std::vector<char> bytes = encode_state_copy(c);
  io::write_file_whole(path, bytes.data(), bytes.size());
}

StateCopy read_state_copy(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot be read");
  return decode_state_copy(std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>()), path);
}

StateCopy decode_state_copy(const std::string& bytes, const std::string& path) {
  constexpr std::size_t head = sizeof kMagic + 2 * sizeof(std::uint32_t) + sizeof(double);
  if (bytes.size() < head || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0)
    throw std::runtime_error(path + ": not a swish state file (no SWSTATE1 header)");
  std::uint32_t knots = 0, balls = 0;
  StateCopy c;
  std::memcpy(&knots, bytes.data() + 8, 4);
  std::memcpy(&balls, bytes.data() + 12, 4);
  std::memcpy(&c.t_s, bytes.data() + 16, 8);
  const std::size_t doubles = 3 * std::size_t{knots} + 7 * std::size_t{balls};
  if (bytes.size() != head + 8 * doubles)
    throw std::runtime_error(path + ": " + std::to_string(bytes.size()) + " bytes where " + std::to_string(knots) +
                             " knots and " + std::to_string(balls) + " balls take " +
                             std::to_string(head + 8 * doubles));
  c.knots.resize(3, knots);
  c.balls.resize(3, balls);
  c.orientations.resize(4, balls);
  const char* p = bytes.data() + head;
  auto take = [&p](double* dst, Eigen::Index n) {
    if (n == 0) return;  // an empty matrix's data() may be null, which memcpy must not be given
    std::memcpy(dst, p, sizeof(double) * static_cast<std::size_t>(n));
    p += sizeof(double) * static_cast<std::size_t>(n);
  };
  take(c.knots.data(), c.knots.size());
  take(c.balls.data(), c.balls.size());
  take(c.orientations.data(), c.orientations.size());
  return c;
}

double Displacement::largest_m() const {
  double m = largest_knot_m;
  for (double b : ball_m) m = std::max(m, b);
  return m;
}

Displacement displacement(const StateCopy& base, const StateCopy& now) {
  Displacement d;
  d.same_counts = base.knots.cols() == now.knots.cols() && base.balls.cols() == now.balls.cols();
  if (!d.same_counts) return d;
  for (Eigen::Index k = 0; k < base.knots.cols(); ++k) {
    const double m = (now.knots.col(k) - base.knots.col(k)).norm();
    if (m > d.largest_knot_m) {
      d.largest_knot_m = m;
      d.largest_knot = k;
    }
  }
  for (Eigen::Index b = 0; b < base.balls.cols(); ++b)
    d.ball_m.push_back((now.balls.col(b) - base.balls.col(b)).norm());
  return d;
}

std::string length_text(double m) {
  std::ostringstream o;
  const double mm = 1000.0 * m;
  if (m == 0.0)
    o << "0 mm";
  else if (mm >= 1000.0)
    o << std::fixed << std::setprecision(2) << m << " m";
  else if (mm >= 10.0)
    o << std::fixed << std::setprecision(0) << mm << " mm";
  else if (mm >= 0.1)
    o << std::fixed << std::setprecision(1) << mm << " mm";
  else
    o << std::setprecision(2) << 1000.0 * mm << " \u00b5m";
  return o.str();
}

std::string describe(const Displacement& d, const StateCopy& base, const StateCopy& now) {
  if (base.knots.cols() != now.knots.cols())
    return "the net has " + std::to_string(now.knots.cols()) + " knots, the baseline's " +
           std::to_string(base.knots.cols());
  if (base.balls.cols() != now.balls.cols())
    return std::to_string(now.balls.cols()) + " balls are in the scene, " + std::to_string(base.balls.cols()) +
           " in the baseline's";
  std::string out = "largest knot displacement " + length_text(d.largest_knot_m);
  if (d.largest_knot >= 0) out += " (knot " + std::to_string(d.largest_knot) + ")";
  for (std::size_t b = 0; b < d.ball_m.size(); ++b)
    out += ", ball " + std::to_string(b) + " moved " + length_text(d.ball_m[b]);
  return out;
}

}  // namespace swish::snapshot
