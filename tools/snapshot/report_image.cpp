#include "tools/snapshot/report_image.hpp"

#include <algorithm>
#include <iostream>
#include <optional>

#include "render/caption.hpp"

namespace swish::snapshot {

namespace {

using io::Image;

Image enlarged(const Image& src, int scale) {
  if (scale == 1) return src;
  Image out;
  out.width = src.width * scale;
  out.height = src.height * scale;
  out.rgba.resize(static_cast<std::size_t>(out.width) * out.height * 4);
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x) std::copy_n(src.row(y / scale) + 4 * (x / scale), 4, out.row(y) + 4 * x);
  return out;
}

// The caption's strip: `text` on black, `width` wide, the font a 20th of the
// panel's height (12 px at least); nothing when the font cannot be had.
std::optional<Image> caption_strip(const std::string& text, int width, int panel_height) {
  const int px = std::max(12, panel_height / 20);
  try {
    const render::Caption caption(text, width, 18 * px);
    Image strip;
    strip.width = width;
    strip.height = 18 * px;
    strip.rgba.assign(static_cast<std::size_t>(width) * strip.height * 4, 0);
    for (std::size_t p = 3; p < strip.rgba.size(); p += 4) strip.rgba[p] = 255;
    caption.draw(strip);
    strip.height = std::min(strip.height, 2 * caption.y() + caption.box_height());
    strip.rgba.resize(static_cast<std::size_t>(width) * strip.height * 4);
    return strip;
  } catch (const std::exception& e) {
    static bool said = false;
    if (!said) std::cerr << "swish: report images without captions: " << e.what() << "\n";
    said = true;
    return std::nullopt;
  }
}

void blit(Image& dst, const Image& src, int x0, int y0) {
  for (int y = 0; y < src.height && y0 + y < dst.height; ++y)
    std::copy_n(src.row(y), std::min(src.width, dst.width - x0) * 4, dst.row(y0 + y) + 4 * x0);
}

}  // namespace

Image report_image(const Image& expected, const Image& actual, const std::vector<render::Rect>& masks,
                   const std::array<std::string, 3>& captions) {
  const int w = std::max(expected.width, actual.width), h = std::max(expected.height, actual.height);
  const int scale = h < 360 ? 2 : 1;
  Image diff;
  if (expected.width == actual.width && expected.height == actual.height)
    diff = render::difference_heat_map(expected, actual, masks);
  const std::array<const Image*, 3> panels = {&expected, &actual, &diff};
  const int pw = w * scale, ph = h * scale, gap = 4 * scale;
  std::array<std::optional<Image>, 3> strips;
  int strip_h = 0;
  for (int i = 0; i < 3; ++i) {
    strips[i] = caption_strip(captions[i], pw, ph);
    if (strips[i]) strip_h = std::max(strip_h, strips[i]->height);
  }
  Image out;
  out.width = 3 * pw + 2 * gap;
  out.height = strip_h + ph;
  out.rgba.assign(static_cast<std::size_t>(out.width) * out.height * 4, 48);  // grey between the panels
  for (int i = 0; i < 3; ++i) {
    const int x0 = i * (pw + gap);
    if (strips[i]) blit(out, *strips[i], x0, 0);
    if (panels[i]->width > 0) blit(out, enlarged(*panels[i], scale), x0, strip_h);
  }
  for (std::size_t p = 3; p < out.rgba.size(); p += 4) out.rgba[p] = 255;
  return out;
}

}  // namespace swish::snapshot
