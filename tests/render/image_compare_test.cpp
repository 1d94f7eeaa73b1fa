// The snapshot comparison on real frames: one string fewer is noticed, a
// frame drawn again is not.

#include "render/image_compare.hpp"

#include <gtest/gtest.h>

#include "tests/render/render_test_support.hpp"

namespace swish::render {
namespace {

using namespace testing_support;

// A close-up of a patch of net: the snapshot comparison must notice one
// string fewer, and must not notice a frame drawn again.
TEST(ImageCompare, OneMissingStringIsReported) {
  DrawList d;
  d.camera.eye = {0, 0.4f, 3};
  d.camera.target = {0, 0, 0};
  for (int i = -5; i <= 5; ++i) {
    const float c = 0.22f * static_cast<float>(i);
    d.segments.push_back({{-1.1f, c, 0}, {1.1f, c, 0}, 0.012f, {0.93f, 0.93f, 0.88f}});
    d.segments.push_back({{c, -1.1f, 0}, {c, 1.1f, 0}, 0.012f, {0.93f, 0.93f, 0.88f}});
  }
  DrawList missing = d;
  missing.segments.erase(missing.segments.begin() + 7);
  const Image a = draw(d, GlBackend::kOsmesa, 4, 320, 180), again = draw(d, GlBackend::kOsmesa, 4, 320, 180);
  const Image b = draw(missing, GlBackend::kOsmesa, 4, 320, 180);
  const Comparison same = compare(a, again, Tolerance{}), diff = compare(a, b, Tolerance{});
  EXPECT_TRUE(same.pass);
  EXPECT_EQ(same.fraction_beyond, 0.0);
  EXPECT_FALSE(diff.pass) << diff.fraction_beyond;
  // The report image shows expected | actual | difference, with red where they differ.
  const Image report = side_by_side(a, b, Tolerance{});
  EXPECT_EQ(report.width, 3 * 320);
  int red = 0;
  for (int y = 0; y < report.height; ++y)
    for (int x = 640; x < 960; ++x) red += report.row(y)[4 * x] == 255 && report.row(y)[4 * x + 1] == 0;
  EXPECT_GT(red, 20);
}

TEST(ImageCompare, DifferentSizesNeverPass) {
  Image a, b;
  a.width = a.height = 4;
  a.rgba.assign(64, 0);
  b.width = 4;
  b.height = 5;
  b.rgba.assign(80, 0);
  EXPECT_FALSE(compare(a, b, Tolerance{}).pass);
}

}  // namespace
}  // namespace swish::render
