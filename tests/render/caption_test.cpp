// Captions on frames: drawn inside their box alone, white text on a box
// that darkens the frame to 0.4, sized to the frame and shrunk to fit it.

#include "render/caption.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

namespace swish::render {
namespace {

io::Image grey(int w, int h, std::uint8_t v) {
  io::Image img;
  img.width = w;
  img.height = h;
  img.rgba.assign(static_cast<std::size_t>(w) * h * 4, v);
  return img;
}

struct Counts {
  int outside_changed = 0, box_dark = 0, text_bright = 0;
};

Counts count(const io::Image& img, const Caption& c, std::uint8_t v) {
  Counts n;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const std::uint8_t p = img.row(y)[4 * x];
      const bool inside = x >= c.x() && x < c.x() + c.box_width() && y >= c.y() && y < c.y() + c.box_height();
      if (!inside) {
        n.outside_changed += p != v ? 1 : 0;
      } else {
        n.box_dark += p == static_cast<std::uint8_t>(0.4 * v + 0.5) ? 1 : 0;
        n.text_bright += p > 200 ? 1 : 0;
      }
    }
  return n;
}

TEST(Caption, DrawsWhiteTextOnADarkBoxAndNothingElse) {
  for (const auto& [w, h] : {std::pair{1280, 720}, std::pair{320, 180}, std::pair{64, 36}}) {
    io::Image img = grey(w, h, 150);
    const Caption c("k = 40 N/m", w, h);
    c.draw(img);
    const Counts n = count(img, c, 150);
    EXPECT_EQ(n.outside_changed, 0) << w << " x " << h;
    EXPECT_GT(n.box_dark, c.box_width() * c.box_height() / 2) << w << " x " << h;
    EXPECT_GT(n.text_bright, 0) << w << " x " << h;
    EXPECT_LE(c.x() + c.box_width(), w);
    EXPECT_LE(c.y() + c.box_height(), h);
    // An 18th of the height (9 px at least), less where that would not fit.
    const int px = std::max(9, static_cast<int>(std::lround(h / 18.0)));
    if (w >= 320) {
      EXPECT_EQ(c.font_px(), px) << w << " x " << h;
    } else {
      EXPECT_LT(c.font_px(), px) << w << " x " << h;
    }
  }
}

TEST(Caption, ALongerTextIsWiderAndTooLongATextShrinksToFit) {
  const Caption short_one("dt", 640, 360), long_one("structural damper 150 N s/m", 640, 360);
  EXPECT_GT(long_one.box_width(), 3 * short_one.box_width());
  EXPECT_EQ(long_one.font_px(), short_one.font_px());
  const std::string very_long(200, 'W');
  const Caption fitted(very_long, 640, 360);
  EXPECT_LT(fitted.font_px(), short_one.font_px());
  EXPECT_LE(fitted.x() + fitted.box_width(), 640);
}

TEST(Caption, Utf8LettersAreDrawnAsTheirGlyphs) {
  io::Image a = grey(320, 180, 100), b = grey(320, 180, 100);
  Caption("u", 320, 180).draw(a);
  Caption("\xc3\xbc", 320, 180).draw(b);  // ü: the same letter with its dots
  int more = 0;
  for (std::size_t k = 0; k < a.rgba.size(); ++k) more += b.rgba[k] > a.rgba[k] ? 1 : 0;
  EXPECT_GT(more, 0);
}

}  // namespace
}  // namespace swish::render
