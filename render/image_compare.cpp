#include "render/image_compare.hpp"

#include <algorithm>
#include <cstdlib>

namespace swish::render {

Comparison compare(const Image& e, const Image& a, const Tolerance& tol) {
  Comparison c;
  c.same_size = e.width == a.width && e.height == a.height && !e.rgba.empty();
  if (!c.same_size) return c;
  const int limit = static_cast<int>(tol.channel * 255.0 + 1e-9);
  long beyond = 0;
  int worst = 0;
  for (std::size_t p = 0; p < e.rgba.size(); p += 4) {
    int d = 0;
    for (int ch = 0; ch < 3; ++ch) d = std::max(d, std::abs(int(e.rgba[p + ch]) - int(a.rgba[p + ch])));
    worst = std::max(worst, d);
    if (d > limit) ++beyond;
  }
  c.fraction_beyond = static_cast<double>(beyond) / (static_cast<double>(e.rgba.size()) / 4.0);
  c.max_diff = worst / 255.0;
  c.pass = c.fraction_beyond <= tol.fraction;
  return c;
}

Image side_by_side(const Image& e, const Image& a, const Tolerance& tol) {
  const int w = std::max(e.width, a.width), h = std::max(e.height, a.height);
  Image out;
  out.width = 3 * w;
  out.height = h;
  out.rgba.assign(static_cast<std::size_t>(out.width) * h * 4, 0);
  auto blit = [&](const Image& src, int x0) {
    for (int y = 0; y < src.height; ++y) std::copy_n(src.row(y), src.width * 4, out.row(y) + 4 * x0);
  };
  blit(e, 0);
  blit(a, w);
  const int limit = static_cast<int>(tol.channel * 255.0 + 1e-9);
  for (int y = 0; y < std::min(e.height, a.height); ++y)
    for (int x = 0; x < std::min(e.width, a.width); ++x) {
      const std::uint8_t* pe = e.row(y) + 4 * x;
      const std::uint8_t* pa = a.row(y) + 4 * x;
      std::uint8_t* po = out.row(y) + 4 * (2 * w + x);
      int d = 0;
      for (int ch = 0; ch < 3; ++ch) {
        const int dc = std::abs(int(pe[ch]) - int(pa[ch]));
        d = std::max(d, dc);
        po[ch] = static_cast<std::uint8_t>(std::min(255, 4 * dc));
      }
      if (d > limit) {
        po[0] = 255;
        po[1] = po[2] = 0;
      }
      po[3] = 255;
    }
  for (std::size_t p = 3; p < out.rgba.size(); p += 4) out.rgba[p] = 255;
  return out;
}

}  // namespace swish::render
