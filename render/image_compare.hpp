#pragma once
// Comparing a frame with its baseline, as snapshot tests do. Two metrics:
// a per-channel tolerance and a cap on the fraction of pixels beyond it (the
// scheme of Blender's and VTK's render tests), or the mean structural
// similarity (SSIM, Wang et al. 2004) of the frames' luminance, tile by
// tile (VTK 9.4 offers SSIM too, in Lab, under a norm of the map). Rectangles
// given as masks are left out of both.

#include <string>
#include <vector>

#include "io/image.hpp"

namespace swish::render {

using io::Image;

// A rectangle of pixels a comparison ignores (x, y from the top left).
struct Rect {
  int x = 0, y = 0, width = 0, height = 0;
  bool contains(int px, int py) const { return px >= x && px < x + width && py >= y && py < y + height; }
};

enum class Metric { kPixels, kSsim };

// "pixels" or "ssim", and back (throws std::invalid_argument).
std::string metric_name(Metric m);
Metric parse_metric(const std::string& s);

struct Tolerance {
  Metric metric = Metric::kPixels;
  // A pixel differs when any channel differs by more than this, in 0..1 of
  // full scale. 0.02 (5 of 255): llvmpipe frames are bit-identical on one
  // Mesa build, and what changes between builds and CPUs is rounding at a
  // level or two; a real change (a moved camera, a missing string) moves
  // channels by tens of levels.
  double channel = 0.02;
  // At most this fraction of pixels may differ. 0.0005 (0.05%, 29 pixels of a
  // 320 x 180 frame): Blender allows 1%, but one string of the basket covers
  // about 0.1% of a small close-up frame and must be caught.
  double fraction = 0.0005;
  // With Metric::kSsim, the least SSIM a tile may have (see kDefaultMinSsim).
  double min_ssim = 0.0;
};

// The default --min-ssim, chosen by measurement (README, "Snapshot tests in
// your project"): above what a 1 cm camera move or one missing string gives
// on the reference basket at 320 x 180, below what rounding gives.
inline constexpr double kDefaultMinSsim = 0.99;

inline constexpr int kSsimTile = 16;

struct Comparison {
  bool same_size = false;
  double fraction_beyond = 1.0;  // fraction of the compared pixels beyond the channel tolerance
  double max_diff = 1.0;         // largest channel difference, 0..1
  double ssim = 0.0;             // mean SSIM of the compared pixels (Metric::kSsim only)
  double ssim_worst_tile = 0.0;  // the least mean SSIM of a kSsimTile-pixel square tile (Metric::kSsim only)
  long compared = 0;             // pixels compared (outside the masks)
  bool pass = false;
};

Comparison compare(const Image& expected, const Image& actual, const Tolerance& tol,
                   const std::vector<Rect>& masks = {});

// The SSIM of each pixel's neighbourhood (an 11-tap Gaussian of sigma 1.5,
// the edges repeated; K1 = 0.01, K2 = 0.03) on luminance (Rec. 709 weights
// of the stored values, 0..1). Row-major, width x height. The images must be
// of one size.
std::vector<float> ssim_map(const Image& a, const Image& b);

// How far each pixel is off: the largest channel difference as a heat map
// (black for none, through purple, red and orange to pale yellow at full
// scale, on a log scale so that a level or two shows: 1 level of 255 is an
// eighth of the way, 5 a third, 50 two thirds), masks shown as grey hatching. The images must be of one size.
Image difference_heat_map(const Image& expected, const Image& actual, const std::vector<Rect>& masks = {});

}  // namespace swish::render
