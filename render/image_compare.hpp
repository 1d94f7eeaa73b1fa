#pragma once
// Comparing a frame with its baseline, as snapshot tests do: a per-channel
// tolerance and a cap on the fraction of pixels beyond it (the scheme of
// Blender's and VTK's render tests).

#include "io/image.hpp"

namespace swish::render {

using io::Image;

struct Tolerance {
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
};

struct Comparison {
  bool same_size = false;
  double fraction_beyond = 1.0;  // fraction of pixels beyond the channel tolerance
  double max_diff = 1.0;         // largest channel difference, 0..1
  bool pass = false;
};

Comparison compare(const Image& expected, const Image& actual, const Tolerance& tol);

// Expected | actual | difference (amplified 4x; red where beyond tolerance),
// side by side, for the report of a failed comparison.
Image side_by_side(const Image& expected, const Image& actual, const Tolerance& tol);

}  // namespace swish::render
