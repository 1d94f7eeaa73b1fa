// The renderer on real contexts and real assets, with scenes whose picture
// is known in outline: sky above, ground below, a ball in the middle, its
// shadow under it; OSMesa and EGL drawing the same pixels.

#include "render/renderer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "tests/render/render_test_support.hpp"

namespace swish::render {
namespace {

using namespace testing_support;

DrawList level_view() {
  DrawList d;
  d.camera.eye = {0, 0, 8};
  d.camera.target = {0, 0, 0};
  d.ground_y = -1.0f;
  return d;
}

MeshInstance ball_at(const Eigen::Vector3f& c, float r) {
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.block<3, 3>(0, 0) *= r;
  m.block<3, 1>(0, 3) = c;
  return {MeshKind::kBall, m, {Eigen::Vector3f(1, 1, 1), Texture::kBall, 40.0f}, true};
}

TEST(Renderer, SkyAboveGroundBelow) {
  const Image img = draw(level_view());
  const Rgb sky = at(img, 80, 2), ground = at(img, 80, 117);
  EXPECT_GT(sky.b, sky.r) << "sky " << sky.r << " " << sky.g << " " << sky.b;
  EXPECT_GT(ground.g, ground.r) << "ground " << ground.r << " " << ground.g << " " << ground.b;
  EXPECT_GT(ground.g, ground.b);
}

// Under a low sun a shadow may run to the horizon, and the shadowed ground is
// drawn over the whole screen. Along the ground's far edge, where the ground
// covers some of a pixel's samples but not its centre, the cached light is
// not there: those samples keep the background's, and no dark seam shows
// (it did, as a dashed line along the horizon).
TEST(Renderer, TheGroundsFarEdgeIsTheSameUnderAFullScreenShadowPass) {
  DrawList bare = level_view();
  bare.light_dir = {1.0f, 0.03f, 0.2f};
  DrawList lit = bare;
  lit.meshes.push_back(ball_at({0, 0, 12}, 0.5f));  // behind the camera: its shadow is out of view
  lit.bounds_min = {-0.5f, -0.5f, 11.5f};
  lit.bounds_max = {0.5f, 0.5f, 12.5f};
  const Image a = draw(bare, GlBackend::kOsmesa, 4, 320, 120), b = draw(lit, GlBackend::kOsmesa, 4, 320, 120);
  int worst = 0;
  for (int y = 0; y < 70; ++y)
    for (int x = 0; x < 320; ++x) {
      const Rgb p = at(a, x, y), q = at(b, x, y);
      worst = std::max({worst, std::abs(p.r - q.r), std::abs(p.g - q.g), std::abs(p.b - q.b)});
    }
  EXPECT_LE(worst, 3);
}

TEST(Renderer, ABallCoversTheCentre) {
  DrawList d = level_view();
  d.meshes.push_back(ball_at({0, 0, 0}, 1.0f));
  d.bounds_min = {-1, -1, -1};
  d.bounds_max = {1, 1, 1};
  const Image with = draw(d), without = draw(level_view());
  // Over the middle 20 x 20 pixels the orange and white panels (and dark
  // seams) are far from the pale blue-white horizon behind the ball.
  long diff = 0;
  for (int y = 50; y < 70; ++y)
    for (int x = 70; x < 90; ++x) {
      const Rgb c = at(with, x, y), bare = at(without, x, y);
      diff += std::abs(c.r - bare.r) + std::abs(c.g - bare.g) + std::abs(c.b - bare.b);
    }
  EXPECT_GT(diff / 400, 60);
  // The corners are still sky and ground.
  EXPECT_EQ(at(with, 2, 2).b, at(without, 2, 2).b);
}

TEST(Renderer, ABallCastsItsShadowOnTheGround) {
  DrawList bare;
  bare.camera.eye = {0, 6, 6};
  bare.camera.target = {0, -1, 0};
  bare.light_dir = {0, 1, 0};  // sun overhead: the shadow is right below the ball
  bare.ground_y = -1.0f;
  DrawList with = bare;
  with.meshes.push_back(ball_at({2.5f, 0.5f, 0}, 0.6f));
  with.bounds_min = {1.9f, -0.1f, -0.6f};
  with.bounds_max = {3.1f, 1.1f, 0.6f};
  const Image a = draw(bare), b = draw(with);
  int shadow = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      const Rgb pa = at(a, x, y), pb = at(b, x, y);
      // Darker ground that is still ground-coloured: shadow, not ball.
      if (pb.luma() < pa.luma() - 30 && pb.g > pb.r && pb.g > pb.b) ++shadow;
    }
  EXPECT_GT(shadow, 60);
}

// A frame submitted (drawn while the caller goes on) and taken later is
// the frame draw() gives, pixel for pixel, with a ball moved between frames
// (so a frame taken is its own, not the one before); submitting twice, or
// taking what was not submitted, is refused.
TEST(Renderer, ASubmittedFrameTakenLaterIsTheDrawnFrame) {
  auto ctx = make_gl_context(GlBackend::kOsmesa);
  Renderer drawn(*ctx, assets(), {160, 120, 4, 1024});
  Renderer submitted(*ctx, assets(), {160, 120, 4, 1024});
  for (float x : {-1.0f, 0.5f, 1.5f}) {
    DrawList d = level_view();
    d.meshes.push_back(ball_at({x, 0, 0}, 0.6f));
    d.bounds_min = {x - 0.6f, -0.6f, -0.6f};
    d.bounds_max = {x + 0.6f, 0.6f, 0.6f};
    const Image want = drawn.draw(d);
    submitted.submit(d);
    EXPECT_THROW(submitted.submit(d), std::logic_error);
    EXPECT_THROW(submitted.draw(d), std::logic_error);
    const Image got = submitted.take();
    EXPECT_EQ(got.rgba, want.rgba) << "ball at x = " << x;
  }
  EXPECT_THROW(submitted.take(), std::logic_error);
}

// The net is drawn last, blended over the solid scene and tested against
// its depth: a string behind a ball leaves the ball's pixels as they were,
// one in front covers them (red on a white and orange ball).
TEST(Renderer, TheNetIsHiddenBehindABallAndCoversItInFront) {
  DrawList bare = level_view();
  bare.meshes.push_back(ball_at({0, 0, 0}, 0.6f));
  bare.bounds_min = {-1.5f, -0.6f, -2.0f};
  bare.bounds_max = {1.5f, 0.6f, 2.0f};
  DrawList behind = bare, in_front = bare;
  behind.segments.push_back({{-1.5f, 0, -2}, {1.5f, 0, -2}, 0.05f, {0.9f, 0.05f, 0.05f}});
  in_front.segments.push_back({{-1.5f, 0, 2}, {1.5f, 0, 2}, 0.05f, {0.9f, 0.05f, 0.05f}});
  const Image a = draw(bare), b = draw(behind), c = draw(in_front);
  for (int x = 75; x <= 85; ++x) {  // the ball spans x 69-91, the strings 58-102
    const Rgb ball = at(a, x, 60), back = at(b, x, 60), front = at(c, x, 60);
    EXPECT_EQ(back.r, ball.r) << x;
    EXPECT_EQ(back.g, ball.g) << x;
    EXPECT_GT(front.r, 2 * front.g) << x << ": " << front.r << " " << front.g << " " << front.b;
  }
  // Beside the ball the string behind shows.
  const Rgb beside = at(b, 62, 60), sky = at(a, 62, 60);
  EXPECT_GT(beside.r, beside.g + 30) << beside.r << " " << beside.g << " " << beside.b;
  EXPECT_LT(sky.r, sky.g);
}

// The net is blended in the order drawn, so its knots come in two layers: a
// knot of its strings' radius under them (hidden where they cross it, as
// depth would hide it), a wider one over them (a red bead on white strings).
TEST(Renderer, AKnotWiderThanItsStringsIsABeadOverThemAndOneAsWideIsHidden) {
  DrawList strings = level_view();
  const Eigen::Vector3f white(0.9f, 0.9f, 0.9f), red(0.9f, 0.05f, 0.05f);
  strings.segments.push_back({{-2, 0, 0}, {2, 0, 0}, 0.15f, white});  // 5 pixels wide: knots do not shrink
  strings.segments.push_back({{0, -2, 0}, {0, 2, 0}, 0.15f, white});
  strings.bounds_min = {-2, -2, -0.5f};
  strings.bounds_max = {2, 2, 0.5f};
  DrawList bead = strings, hidden = strings;
  bead.knots.push_back({{0, 0, 0}, 0.4f, red, 0.15f});
  hidden.knots.push_back({{0, 0, 0}, 0.15f, red, 0.15f});
  const Image a = draw(strings), b = draw(bead), c = draw(hidden);
  const Rgb plain = at(a, 80, 60), over = at(b, 80, 60), under = at(c, 80, 60);
  EXPECT_GT(over.r, over.g + 60) << over.r << " " << over.g << " " << over.b;
  EXPECT_NEAR(under.r, plain.r, 2);
  EXPECT_NEAR(under.g, plain.g, 2);
  // The bead's edge is where its sphere would come out from under the
  // strings' tubes: beside the crossing, past the strings, it shows.
  const Rgb beside = at(b, 84, 56);
  EXPECT_GT(beside.r, beside.g + 30) << beside.r << " " << beside.g << " " << beside.b;
}

TEST(Renderer, OsmesaAndEglDrawTheSamePixels) {
  DrawList d = level_view();
  d.meshes.push_back(ball_at({0.3f, 0, 0}, 1.0f));
  d.segments.push_back({{-2, -0.5f, 1}, {2, 0.8f, 1}, 0.05f, {0.9f, 0.9f, 0.9f}});
  d.knots.push_back({{-1, 1, 1}, 0.1f, {0.8f, 0.2f, 0.1f}});
  const Image o = draw(d, GlBackend::kOsmesa);
  Image e;
  try {
    e = draw(d, GlBackend::kEgl);
  } catch (const GlError& err) {
    GTEST_SKIP() << "no EGL here: " << err.what();
  }
  ASSERT_EQ(o.rgba.size(), e.rgba.size());
  EXPECT_TRUE(o.rgba == e.rgba);
}

TEST(Renderer, MultisamplingAddsEdgeShades) {
  DrawList d = level_view();
  d.meshes.push_back(ball_at({0, 0, 0}, 1.0f));
  auto shades = [](const Image& img) {
    std::set<std::uint32_t> s;
    for (std::size_t k = 0; k < img.rgba.size(); k += 4)
      s.insert(std::uint32_t(img.rgba[k]) << 16 | std::uint32_t(img.rgba[k + 1]) << 8 | img.rgba[k + 2]);
    return s.size();
  };
  EXPECT_GT(shades(draw(d, GlBackend::kOsmesa, 4)), shades(draw(d, GlBackend::kOsmesa, 1)));
}

// A dark string's ink in each row of the middle, in pixels of full
// darkness: (bare - pixel) / (bare - a fully covered pixel), summed across
// the row, against the same frame without it.
std::vector<double> ink_per_row(const Image& img, const Image& bare, const Image& thick) {
  std::vector<double> ink;
  for (int y = 48; y < 72; ++y) {
    const double full = at(thick, thick.width / 2, y).luma();
    double sum = 0.0;
    for (int x = 0; x < img.width; ++x) {
      const double b = at(bare, x, y).luma();
      sum += std::max(0.0, b - at(img, x, y).luma()) / std::max(1.0, b - full);
    }
    ink.push_back(sum);
  }
  return ink;
}

// Strings thinner than a pixel fade with their width instead of aliasing or
// vanishing: a string 0.1 to 0.4 pixels wide (eye 8 m away, 120 rows at 45
// degrees: 5.5 cm a pixel) leaves its width's share of ink on average over
// the rows, within a third (4x MSAA: a row's ink comes in quarters of a
// pixel), and from 0.2 pixels no gap of more than two rows; single-sampled,
// the same share within a half.
TEST(Renderer, ThinStringsFadeWithTheirWidth) {
  const double pixel = 2.0 * 8.0 * std::tan(22.5 * M_PI / 180.0) / 120.0;
  for (const int samples : {4, 1}) {
    auto string_of = [&](float r) {
      DrawList d = level_view();
      d.segments.push_back({{-0.1f, -0.9f, 0}, {0.1f, 0.9f, 0}, r, {0.02f, 0.02f, 0.02f}});
      return draw(d, GlBackend::kOsmesa, samples);
    };
    const Image thick = string_of(0.2f), bare = draw(level_view(), GlBackend::kOsmesa, samples);
    for (const float r : {0.003f, 0.006f, 0.011f}) {
      const std::vector<double> ink = ink_per_row(string_of(r), bare, thick);
      double mean = 0.0;
      int gap = 0, longest = 0;
      for (const double v : ink) {
        mean += v / static_cast<double>(ink.size());
        gap = v < 0.01 ? gap + 1 : 0;
        longest = std::max(longest, gap);
      }
      const double expected = 2.0 * r / pixel;
      EXPECT_NEAR(mean / expected, 1.0, samples == 4 ? 0.34 : 0.5)
          << samples << " samples, radius " << r << ": " << mean << " px of ink, " << expected << " wide";
      if (samples == 4 && expected > 0.2) {
        EXPECT_LE(longest, 2) << "radius " << r << ": a gap of " << longest << " rows";
      }
    }
  }
}

// A net's knot shrinks with the strings while they are thin, and is not
// drawn once they are under a pixel and a half (it would only ink their
// crossing again): 60 knots 3.6 pixels across with strings 1.8 pixels wide
// (radius 0.05 m, 5.5 cm a pixel) shrink nearly to the strings' radius and
// leave about a quarter of the ink (their area's share) of the same knots
// as frame joints (shrink_to 0); with strings 0.7 pixels wide, none.
TEST(Renderer, KnotsShrinkWithThinStrings) {
  auto knot_ink = [](float shrink_to) {
    DrawList d = level_view();
    for (int k = 0; k < 60; ++k)
      d.knots.push_back({{-1.5f + 0.25f * static_cast<float>(k % 12), -0.6f + 0.3f * static_cast<float>(k / 12), 0},
                         0.1f,
                         {0.02f, 0.02f, 0.02f},
                         shrink_to});
    const Image img = draw(d), bare = draw(level_view());
    double sum = 0.0;
    for (int y = 0; y < img.height; ++y)
      for (int x = 0; x < img.width; ++x) sum += std::max(0, at(bare, x, y).luma() - at(img, x, y).luma());
    return sum;
  };
  const double own = knot_ink(0.0f), shrunk = knot_ink(0.05f), gone = knot_ink(0.02f);
  ASSERT_GT(own, 0.0);
  EXPECT_NEAR(shrunk / own, 0.27, 0.12) << shrunk << " against " << own;
  EXPECT_EQ(gone, 0.0);
}

// The light a pixel shows, before the renderer's tone map and display
// encoding (lighting.glsl's encode, undone): shadows darken this in
// proportion to the sun they take away.
double radiance(const Rgb& c) {
  auto channel = [](int v) {
    const double t = std::pow(v / 255.0, 2.2);
    return 0.85 * t / std::max(1e-6, 1.0 - t);
  };
  return 0.2126 * channel(c.r) + 0.7152 * channel(c.g) + 0.0722 * channel(c.b);
}

// A thin string's shadow carries the string's width, fading when it is
// thinner than a pixel instead of aliasing: a string 0.5 m above the ground,
// seen from straight above (3.45 cm a pixel), under a sun 45 degrees up
// across it, casts a shadow 2 r / cos 45 wide. Its ink in each column (the
// light it takes away, in pixels of full shadow) is that width on average
// within a third, and from half a pixel wide with no gap of more than two
// columns, where the shadow map's texels are at most half a pixel (the
// lookup filters over the pixel, a caster thinner than a texel and a half
// is dithered over its share of the texels); with coarser texels (0.7 and
// 2.3 pixels here), within a half (the dither then shows as dashes). No column is
// darkened (by a tenth) over more rows than the width and three and a half
// texels (the caster drawn at least a texel and a half wide, the lookups'
// half-texel offsets and their bilinear blend) and one.
TEST(Renderer, ThinStringsCastShadowsOfTheirWidth) {
  const double pixel = 2.0 * 5.0 * std::tan(22.5 * M_PI / 180.0) / 120.0;
  auto view = [](float bounds) {
    DrawList d;
    d.camera.eye = {0, 4, 0};
    d.camera.target = {0, -1, 0};
    d.camera.up = {0, 0, -1};
    d.light_dir = {0, 1, 1};
    d.ground_y = -1.0f;
    d.bounds_min = {-bounds, -0.6f, -0.6f - bounds};
    d.bounds_max = {bounds, -0.4f, -0.6f + bounds};
    return d;
  };
  for (const float bounds : {2.0f, 6.0f, 20.0f}) {  // texels of 5.5, 16.6 and 55 mm (0.23, 0.68, 2.3 px across)
    auto string_of = [&](float r) {
      DrawList d = view(bounds);
      d.segments.push_back({{-2.5f, -0.5f, -0.75f}, {2.5f, -0.5f, -0.45f}, r, {0.9f, 0.9f, 0.9f}});
      return draw(d);
    };
    const Image bare = draw(view(bounds)), thick = string_of(0.1f);
    const double texel = 2.0 * std::sqrt(2.0) * bounds / 1024.0;   // the light box's width over the map's
    const double texel_px = texel / std::cos(M_PI / 4.0) / pixel;  // a texel's length across the shadow
    for (const float r : {0.004f, 0.008f, 0.016f, 0.035f, 0.06f}) {
      const Image img = string_of(r);
      const double expected = 2.0 * r / std::cos(M_PI / 4.0) / pixel;
      double mean = 0.0;
      int gap = 0, longest = 0, widest = 0;
      for (int x = 10; x < 150; ++x) {
        double ink = 0.0, full = 1e9;  // full: the thick string's full shadow
        int rows = 0;
        for (int y = 14; y < 46; ++y) full = std::min(full, radiance(at(thick, x, y)));
        for (int y = 14; y < 46; ++y) {  // the shadow's rows, clear of the string (rows 33 to 50)
          const double b = radiance(at(bare, x, y));
          const double dark = std::max(0.0, b - radiance(at(img, x, y))) / std::max(1e-3, b - full);
          ink += dark;
          rows += dark > 0.1 ? 1 : 0;
        }
        mean += ink / 140.0;
        gap = ink < 0.02 ? gap + 1 : 0;
        longest = std::max(longest, gap);
        widest = std::max(widest, rows);
      }
      const std::string what = "texels of " + std::to_string(texel * 1000) + " mm, radius " + std::to_string(r) + ": ";
      const bool fine = texel_px <= 0.5;  // the map's texels at most half a pixel
      EXPECT_NEAR(mean / expected, 1.0, fine ? 0.34 : 0.5) << what << mean << " px of ink, " << expected << " wide";
      if (fine && expected > 0.5) {
        EXPECT_LE(longest, 2) << what << "a gap of " << longest << " columns";
      }
      EXPECT_LE(widest, static_cast<int>(std::ceil(expected + 3.5 * texel_px)) + 1)
          << what << "darkened over " << widest << " rows";
    }
  }
}

}  // namespace
}  // namespace swish::render
