#pragma once
// A caption drawn on frames (render --caption, the run's --label): the text
// in DejaVu Sans Bold, white on a translucent black box at the top left,
// sized to the frame as swish compare's tile labels are, drawn with
// FreeType once and blended into each frame the same way (same frames,
// same pixels).

#include <string>
#include <vector>

#include "io/image.hpp"

namespace swish::render {

// The labels' font file (fonts-dejavu-core), or "" when it is not installed.
std::string label_font_file();

class Caption {
 public:
  // The caption `text` (UTF-8) for frames of `width` x `height`: a font size
  // of a 18th of the height (9 px at least), smaller when that would not fit
  // the width. Throws std::runtime_error when the font is missing or
  // FreeType cannot read it.
  Caption(const std::string& text, int width, int height);

  // Blends the caption into `img` (of the size given above).
  void draw(io::Image& img) const;

  // The box's place and size in the frame, and the font size used.
  int x() const { return x_; }
  int y() const { return y_; }
  int box_width() const { return w_; }
  int box_height() const { return h_; }
  int font_px() const { return px_; }

 private:
  int x_ = 0, y_ = 0, w_ = 0, h_ = 0, px_ = 0;
  std::vector<float> ink_;  // the text's coverage over the box, w_ x h_
};

}  // namespace swish::render
