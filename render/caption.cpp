#include "render/caption.hpp"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <stdexcept>

namespace swish::render {

std::string label_font_file() {
  for (const char* f :
       {"/usr/share/fonts/truetype/dejavu/DejaVuSans-Bold.ttf", "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"})
    if (std::filesystem::exists(f)) return f;
  return "";
}

namespace {

// UTF-8 to code points; a byte that starts no valid sequence stands for
// itself (Latin-1), so nothing is dropped silently.
std::vector<char32_t> code_points(const std::string& s) {
  std::vector<char32_t> out;
  for (std::size_t i = 0; i < s.size();) {
    const auto b = static_cast<unsigned char>(s[i]);
    const int n = b < 0x80 ? 1 : (b >> 5) == 0x6 ? 2 : (b >> 4) == 0xe ? 3 : (b >> 3) == 0x1e ? 4 : 0;
    bool ok = n > 0 && i + n <= s.size();
    char32_t c = n == 1 ? b : n == 2 ? (b & 0x1f) : n == 3 ? (b & 0x0f) : (b & 0x07);
    for (int k = 1; ok && k < n; ++k) {
      const auto t = static_cast<unsigned char>(s[i + k]);
      ok = (t >> 6) == 0x2;
      c = (c << 6) | (t & 0x3f);
    }
    out.push_back(ok ? c : b);
    i += ok ? static_cast<std::size_t>(n) : 1;
  }
  return out;
}

struct Library {
  FT_Library lib = nullptr;
  FT_Face face = nullptr;
  explicit Library(const std::string& file) {
    if (FT_Init_FreeType(&lib) != 0) throw std::runtime_error("--caption: FreeType could not start");
    if (FT_New_Face(lib, file.c_str(), 0, &face) != 0)
      throw std::runtime_error("--caption: FreeType cannot read the font " + file);
  }
  ~Library() {
    if (face) FT_Done_Face(face);
    if (lib) FT_Done_FreeType(lib);
  }
  Library(const Library&) = delete;
  Library& operator=(const Library&) = delete;
};

// Lays the text out at the face's current size: each glyph loaded with
// `load` (FT_LOAD_DEFAULT to measure, FT_LOAD_RENDER to draw) and handed to
// `each` with the pen's position (26.6 fixed point) before its advance;
// returns the text's width in pixels.
template <class Each>
int lay_out(FT_Face face, const std::vector<char32_t>& text, FT_Int32 load, Each each) {
  long pen = 0;
  FT_UInt previous = 0;
  for (const char32_t c : text) {
    const FT_UInt glyph = FT_Get_Char_Index(face, c);
    if (previous && glyph && FT_HAS_KERNING(face)) {
      FT_Vector k;
      FT_Get_Kerning(face, previous, glyph, FT_KERNING_DEFAULT, &k);
      pen += k.x;
    }
    previous = glyph;
    if (FT_Load_Glyph(face, glyph, load) != 0) continue;
    each(face->glyph, pen);
    pen += face->glyph->advance.x;
  }
  return static_cast<int>((pen + 63) >> 6);
}

int text_width(FT_Face face, const std::vector<char32_t>& text) {
  return lay_out(face, text, FT_LOAD_DEFAULT, [](FT_GlyphSlot, long) {});
}

}  // namespace

Caption::Caption(const std::string& text, int width, int height) {
  const std::string file = label_font_file();
  if (file.empty())
    throw std::runtime_error(
        "--caption needs the DejaVu fonts, which are not installed (apt-get install fonts-dejavu-core)");
  Library ft(file);
  const std::vector<char32_t> chars = code_points(text);
  px_ = std::max(9, static_cast<int>(std::lround(height / 18.0)));
  const int margin = std::max(3, px_ / 3), border = std::max(2, px_ / 4);
  FT_Set_Pixel_Sizes(ft.face, 0, static_cast<FT_UInt>(px_));
  const int room = width - 2 * margin - 2 * border;
  if (const int wide = text_width(ft.face, chars); wide > room && room > 0) {
    px_ = std::max(6, px_ * room / wide);
    FT_Set_Pixel_Sizes(ft.face, 0, static_cast<FT_UInt>(px_));
  }
  const int ascender = static_cast<int>(ft.face->size->metrics.ascender >> 6);
  const int descender = static_cast<int>(-ft.face->size->metrics.descender >> 6);
  x_ = margin;
  y_ = margin;
  w_ = std::min(width - x_, text_width(ft.face, chars) + 2 * border);
  h_ = std::min(height - y_, ascender + descender + 2 * border);
  ink_.assign(static_cast<std::size_t>(std::max(0, w_)) * static_cast<std::size_t>(std::max(0, h_)), 0.0f);
  lay_out(ft.face, chars, FT_LOAD_RENDER, [&](FT_GlyphSlot g, long pen) {
    const FT_Bitmap& bm = g->bitmap;
    const int left = border + static_cast<int>(pen >> 6) + g->bitmap_left, top = border + ascender - g->bitmap_top;
    for (unsigned r = 0; r < bm.rows; ++r)
      for (unsigned col = 0; col < bm.width; ++col) {
        const int bx = left + static_cast<int>(col), by = top + static_cast<int>(r);
        if (bx < 0 || by < 0 || bx >= w_ || by >= h_) continue;
        float& v = ink_[static_cast<std::size_t>(by) * static_cast<std::size_t>(w_) + static_cast<std::size_t>(bx)];
        v = std::max(v, bm.buffer[r * static_cast<unsigned>(bm.pitch) + col] / 255.0f);
      }
  });
}

void Caption::draw(io::Image& img) const {
  for (int by = 0; by < h_; ++by) {
    std::uint8_t* row = img.row(y_ + by) + 4 * x_;
    for (int bx = 0; bx < w_; ++bx) {
      const float ink =
          ink_[static_cast<std::size_t>(by) * static_cast<std::size_t>(w_) + static_cast<std::size_t>(bx)];
      for (int c = 0; c < 3; ++c) {
        const float under = 0.4f * row[4 * bx + c];  // black at 0.6 over the frame, then white by the ink
        row[4 * bx + c] = static_cast<std::uint8_t>(std::lround(under + ink * (255.0f - under)));
      }
    }
  }
}

}  // namespace swish::render
