#pragma once
// A failed frame's report image: expected | actual | difference side by
// side, each with its caption above it (what it is and the figures), the
// difference as a heat map of how far each pixel is off. Frames under 360
// rows are shown twice their size (each pixel a 2 x 2 block) so that a
// string's pixels can be seen.

#include <array>
#include <string>
#include <vector>

#include "io/image.hpp"
#include "render/image_compare.hpp"

namespace swish::snapshot {

// `captions`: expected's, actual's, the difference's. The frames may differ
// in size (the difference is then left black).
io::Image report_image(const io::Image& expected, const io::Image& actual, const std::vector<render::Rect>& masks,
                       const std::array<std::string, 3>& captions);

}  // namespace swish::snapshot
