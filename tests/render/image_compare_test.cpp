// The snapshot comparison: on real frames one string fewer is noticed by
// both metrics and a frame drawn again is not; SSIM against its closed form
// on flat images; masks leave their pixels out; the heat map's scale.

#include "render/image_compare.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tests/render/render_test_support.hpp"

namespace swish::render {
namespace {

using namespace testing_support;

Image flat(int w, int h, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  Image img;
  img.width = w;
  img.height = h;
  img.rgba.resize(static_cast<std::size_t>(w) * h * 4);
  for (std::size_t p = 0; p < img.rgba.size(); p += 4) {
    img.rgba[p] = r;
    img.rgba[p + 1] = g;
    img.rgba[p + 2] = b;
    img.rgba[p + 3] = 255;
  }
  return img;
}

Tolerance ssim_tolerance() {
  Tolerance t;
  t.metric = Metric::kSsim;
  t.min_ssim = kDefaultMinSsim;
  return t;
}

// A close-up of a patch of net, and the same with one string fewer.
struct NetPatch {
  Image a, again, missing;
};
const NetPatch& net_patch() {
  static const NetPatch p = [] {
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
    return NetPatch{draw(d, GlBackend::kOsmesa, 4, 320, 180), draw(d, GlBackend::kOsmesa, 4, 320, 180),
                    draw(missing, GlBackend::kOsmesa, 4, 320, 180)};
  }();
  return p;
}

TEST(ImageCompare, OneMissingStringIsReportedByBothMetrics) {
  const NetPatch& p = net_patch();
  const Comparison same = compare(p.a, p.again, Tolerance{}), diff = compare(p.a, p.missing, Tolerance{});
  EXPECT_TRUE(same.pass);
  EXPECT_EQ(same.fraction_beyond, 0.0);
  EXPECT_FALSE(diff.pass) << diff.fraction_beyond;
  const Comparison s_same = compare(p.a, p.again, ssim_tolerance()), s_diff = compare(p.a, p.missing, ssim_tolerance());
  EXPECT_TRUE(s_same.pass);
  EXPECT_DOUBLE_EQ(s_same.ssim, 1.0);
  EXPECT_FALSE(s_diff.pass) << "worst tile " << s_diff.ssim_worst_tile;
  // The string is a small part of the frame: the mean hardly moves, its tiles do.
  EXPECT_GT(s_diff.ssim, 0.98) << "tile " << s_diff.ssim_worst_tile;
  EXPECT_LT(s_diff.ssim_worst_tile, kDefaultMinSsim - 0.05);
}

// On flat images the variances vanish and SSIM is its luminance term,
// (2 a b + C1) / (a^2 + b^2 + C1), with C1 = 0.01^2.
TEST(ImageCompare, SsimOfFlatImagesIsTheLuminanceTerm) {
  for (const auto& [va, vb] :
       std::vector<std::pair<std::uint8_t, std::uint8_t>>{{100, 100}, {100, 110}, {30, 200}, {0, 255}}) {
    const Image a = flat(40, 30, va, va, va), b = flat(40, 30, vb, vb, vb);
    const double x = va / 255.0, y = vb / 255.0, c1 = 1e-4;
    const double expected = (2 * x * y + c1) / (x * x + y * y + c1);
    const std::vector<float> s = ssim_map(a, b);
    for (float v : s) ASSERT_NEAR(v, expected, 1e-4) << va << " against " << vb;
    EXPECT_NEAR(compare(a, b, ssim_tolerance()).ssim, expected, 1e-4);
  }
  // Luminance weighs green most (Rec. 709): pure green against black is further off than pure blue.
  const Image black = flat(20, 20, 0, 0, 0);
  EXPECT_LT(compare(black, flat(20, 20, 0, 255, 0), ssim_tolerance()).ssim,
            compare(black, flat(20, 20, 0, 0, 255), ssim_tolerance()).ssim);
}

Image with_noise(const Image& img, int levels) {
  Image noisy = img;
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> step(-levels, levels);
  for (std::size_t i = 0; i < noisy.rgba.size(); ++i)
    if (i % 4 != 3) noisy.rgba[i] = static_cast<std::uint8_t>(std::clamp(noisy.rgba[i] + step(rng), 0, 255));
  return noisy;
}

// Rounding a level either way over the whole frame passes both metrics'
// defaults (a level or two is what changes between Mesa builds); noise of
// two levels everywhere passes the pixels' and fails SSIM's, which is
// stricter on flat regions (README: Metrics and their defaults).
TEST(ImageCompare, RoundingByALevelPassesBothDefaultsTwoLevelsOfNoiseOnlyPixels) {
  const NetPatch& p = net_patch();
  const Image one = with_noise(p.a, 1), two = with_noise(p.a, 2);
  const Comparison px = compare(p.a, one, Tolerance{}), s = compare(p.a, one, ssim_tolerance());
  EXPECT_TRUE(px.pass);
  EXPECT_TRUE(s.pass) << "worst tile " << s.ssim_worst_tile << ", mean " << s.ssim;
  EXPECT_GT(s.ssim_worst_tile, 0.993);
  EXPECT_TRUE(compare(p.a, two, Tolerance{}).pass);
  const Comparison s2 = compare(p.a, two, ssim_tolerance());
  EXPECT_FALSE(s2.pass) << "worst tile " << s2.ssim_worst_tile;
}

TEST(ImageCompare, MasksLeaveTheirPixelsOut) {
  Image a = flat(64, 48, 90, 90, 90), b = a;
  for (int y = 10; y < 20; ++y)
    for (int x = 30; x < 50; ++x) b.row(y)[4 * x] = 250;
  const Comparison open = compare(a, b, Tolerance{});
  EXPECT_FALSE(open.pass);
  EXPECT_NEAR(open.fraction_beyond, 200.0 / (64 * 48), 1e-12);
  const std::vector<Rect> masks = {{30, 10, 20, 10}};
  const Comparison masked = compare(a, b, Tolerance{}, masks);
  EXPECT_TRUE(masked.pass);
  EXPECT_EQ(masked.compared, 64 * 48 - 200);
  EXPECT_EQ(masked.max_diff, 0.0);
  // A mask one pixel short leaves a column of differing pixels in.
  const Comparison short_mask = compare(a, b, Tolerance{}, {{30, 10, 19, 10}});
  EXPECT_NEAR(short_mask.fraction_beyond, 10.0 / (64 * 48 - 190), 1e-12);
  // SSIM too: the blur reaches past the mask, so only a mask wider than
  // the change by the window's reach passes.
  EXPECT_FALSE(compare(a, b, ssim_tolerance()).pass);
  EXPECT_TRUE(compare(a, b, ssim_tolerance(), {{25, 5, 30, 20}}).pass);
}

// Black where equal; a level off is an eighth of the way up the ramp, full
// scale its pale yellow end; masks hatched grey.
TEST(ImageCompare, HeatMapShowsHowFarOffOnALogScale) {
  Image a = flat(8, 4, 100, 100, 100), b = a;
  b.row(0)[4 * 1] = 101;  // one level
  b.row(0)[4 * 2] = 150;  // fifty levels
  b.row(0)[4 * 3] = 0;
  a.row(0)[4 * 3] = 255;  // full scale
  const Image h = difference_heat_map(a, b, {{0, 2, 8, 2}});
  auto px = [&](int x, int y) { return std::array<int, 3>{h.row(y)[4 * x], h.row(y)[4 * x + 1], h.row(y)[4 * x + 2]}; };
  EXPECT_EQ(px(0, 0), (std::array<int, 3>{0, 0, 0}));
  const auto one = px(1, 0), fifty = px(2, 0), full = px(3, 0);
  EXPECT_GT(one[0] + one[2], 20);  // a level shows
  EXPECT_LT(one[0], fifty[0]);
  EXPECT_EQ(full, (std::array<int, 3>{252, 250, 163}));
  EXPECT_EQ(px(0, 2)[0], px(0, 2)[1]);  // grey under the mask
  EXPECT_GT(px(0, 2)[0], 50);
}

TEST(ImageCompare, DifferentSizesNeverPass) {
  Image a, b;
  a.width = a.height = 4;
  a.rgba.assign(64, 0);
  b.width = 4;
  b.height = 5;
  b.rgba.assign(80, 0);
  EXPECT_FALSE(compare(a, b, Tolerance{}).pass);
  EXPECT_FALSE(compare(a, b, ssim_tolerance()).pass);
}

TEST(ImageCompare, MetricNamesRoundTrip) {
  EXPECT_EQ(parse_metric(metric_name(Metric::kSsim)), Metric::kSsim);
  EXPECT_EQ(parse_metric(metric_name(Metric::kPixels)), Metric::kPixels);
  EXPECT_THROW(parse_metric("flip"), std::invalid_argument);
}

}  // namespace
}  // namespace swish::render
