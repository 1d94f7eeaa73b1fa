#include "render/image_compare.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace swish::render {

namespace {

bool masked(const std::vector<Rect>& masks, int x, int y) {
  return std::any_of(masks.begin(), masks.end(), [&](const Rect& r) { return r.contains(x, y); });
}

int channel_difference(const std::uint8_t* p, const std::uint8_t* q) {
  int d = 0;
  for (int ch = 0; ch < 3; ++ch) d = std::max(d, std::abs(int(p[ch]) - int(q[ch])));
  return d;
}

// Luminance, 0..1, Rec. 709 weights of the stored (sRGB-encoded) values.
std::vector<float> luminance(const Image& img) {
  std::vector<float> y(static_cast<std::size_t>(img.width) * img.height);
  for (std::size_t p = 0; p < y.size(); ++p) {
    const std::uint8_t* c = img.rgba.data() + 4 * p;
    y[p] = static_cast<float>((0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2]) / 255.0);
  }
  return y;
}

// The 11-tap Gaussian of sigma 1.5, normalised.
std::array<float, 11> gaussian_taps() {
  std::array<float, 11> w{};
  double sum = 0.0;
  for (int i = 0; i < 11; ++i) sum += std::exp(-0.5 * (i - 5) * (i - 5) / (1.5 * 1.5));
  for (int i = 0; i < 11; ++i) w[i] = static_cast<float>(std::exp(-0.5 * (i - 5) * (i - 5) / (1.5 * 1.5)) / sum);
  return w;
}

// The plane blurred by the Gaussian along rows, then columns, edges repeated.
std::vector<float> blur(const std::vector<float>& in, int w, int h) {
  static const std::array<float, 11> taps = gaussian_taps();
  std::vector<float> rows(in.size()), out(in.size());
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      float s = 0.0f;
      for (int i = 0; i < 11; ++i) s += taps[i] * in[static_cast<std::size_t>(y) * w + std::clamp(x + i - 5, 0, w - 1)];
      rows[static_cast<std::size_t>(y) * w + x] = s;
    }
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      float s = 0.0f;
      for (int i = 0; i < 11; ++i)
        s += taps[i] * rows[static_cast<std::size_t>(std::clamp(y + i - 5, 0, h - 1)) * w + x];
      out[static_cast<std::size_t>(y) * w + x] = s;
    }
  return out;
}

// The least mean SSIM over kSsimTile x kSsimTile tiles (a tile at an edge
// or under a mask counts when a quarter of it is compared).
double worst_tile(const std::vector<float>& s, int w, int h, const std::vector<Rect>& masks) {
  double worst = 1.0;
  for (int ty = 0; ty < h; ty += kSsimTile)
    for (int tx = 0; tx < w; tx += kSsimTile) {
      double sum = 0.0;
      int n = 0;
      for (int y = ty; y < std::min(h, ty + kSsimTile); ++y)
        for (int x = tx; x < std::min(w, tx + kSsimTile); ++x)
          if (!masked(masks, x, y)) {
            sum += s[static_cast<std::size_t>(y) * w + x];
            ++n;
          }
      if (4 * n >= kSsimTile * kSsimTile) worst = std::min(worst, sum / n);
    }
  return worst;
}

}  // namespace

std::string metric_name(Metric m) { return m == Metric::kSsim ? "ssim" : "pixels"; }

Metric parse_metric(const std::string& s) {
  if (s == "pixels") return Metric::kPixels;
  if (s == "ssim") return Metric::kSsim;
  throw std::invalid_argument("unknown metric " + s + " (pixels or ssim)");
}

std::vector<float> ssim_map(const Image& a, const Image& b) {
  const int w = a.width, h = a.height;
  const std::vector<float> x = luminance(a), y = luminance(b);
  std::vector<float> xx(x.size()), yy(x.size()), xy(x.size());
  for (std::size_t p = 0; p < x.size(); ++p) {
    xx[p] = x[p] * x[p];
    yy[p] = y[p] * y[p];
    xy[p] = x[p] * y[p];
  }
  const std::vector<float> mx = blur(x, w, h), my = blur(y, w, h), sxx = blur(xx, w, h), syy = blur(yy, w, h),
                           sxy = blur(xy, w, h);
  constexpr float c1 = 0.01f * 0.01f, c2 = 0.03f * 0.03f;
  std::vector<float> s(x.size());
  for (std::size_t p = 0; p < s.size(); ++p) {
    const float vx = sxx[p] - mx[p] * mx[p], vy = syy[p] - my[p] * my[p], cxy = sxy[p] - mx[p] * my[p];
    s[p] = ((2 * mx[p] * my[p] + c1) * (2 * cxy + c2)) / ((mx[p] * mx[p] + my[p] * my[p] + c1) * (vx + vy + c2));
  }
  return s;
}

Comparison compare(const Image& e, const Image& a, const Tolerance& tol, const std::vector<Rect>& masks) {
  Comparison c;
  c.same_size = e.width == a.width && e.height == a.height && !e.rgba.empty();
  if (!c.same_size) return c;
  const int limit = static_cast<int>(tol.channel * 255.0 + 1e-9);
  const std::vector<float> s = tol.metric == Metric::kSsim ? ssim_map(e, a) : std::vector<float>{};
  long beyond = 0;
  int worst = 0;
  double ssim_sum = 0.0;
  for (int y = 0; y < e.height; ++y)
    for (int x = 0; x < e.width; ++x) {
      if (masked(masks, x, y)) continue;
      const int d = channel_difference(e.row(y) + 4 * x, a.row(y) + 4 * x);
      worst = std::max(worst, d);
      if (d > limit) ++beyond;
      if (!s.empty()) ssim_sum += s[static_cast<std::size_t>(y) * e.width + x];
      ++c.compared;
    }
  if (!s.empty()) c.ssim_worst_tile = worst_tile(s, e.width, e.height, masks);
  const double n = static_cast<double>(std::max(1L, c.compared));
  c.fraction_beyond = static_cast<double>(beyond) / n;
  c.max_diff = worst / 255.0;
  c.ssim = c.compared ? ssim_sum / n : 1.0;
  c.pass = tol.metric == Metric::kSsim ? c.ssim_worst_tile >= tol.min_ssim : c.fraction_beyond <= tol.fraction;
  return c;
}

Image difference_heat_map(const Image& e, const Image& a, const std::vector<Rect>& masks) {
  // Stops of the ramp (an inferno-like map), at 0, 1/4, 1/2, 3/4, 1.
  static constexpr float kStops[5][3] = {
      {0, 0, 0}, {0.34f, 0.06f, 0.43f}, {0.78f, 0.19f, 0.34f}, {0.98f, 0.55f, 0.05f}, {0.99f, 0.98f, 0.64f}};
  Image out;
  out.width = e.width;
  out.height = e.height;
  out.rgba.assign(e.rgba.size(), 255);
  for (int y = 0; y < e.height; ++y)
    for (int x = 0; x < e.width; ++x) {
      std::uint8_t* po = out.row(y) + 4 * x;
      if (masked(masks, x, y)) {
        const std::uint8_t grey = ((x + y) / 3) % 2 ? 70 : 110;
        po[0] = po[1] = po[2] = grey;
        continue;
      }
      const float d = static_cast<float>(channel_difference(e.row(y) + 4 * x, a.row(y) + 4 * x));
      const float t = 4.0f * std::log1p(d) / std::log(256.0f);
      const int i = std::min(3, static_cast<int>(t));
      const float f = std::min(1.0f, t - static_cast<float>(i));
      for (int ch = 0; ch < 3; ++ch)
        po[ch] =
            static_cast<std::uint8_t>(std::lround(255.0f * (kStops[i][ch] + f * (kStops[i + 1][ch] - kStops[i][ch]))));
    }
  return out;
}

}  // namespace swish::render
