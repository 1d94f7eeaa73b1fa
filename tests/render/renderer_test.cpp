// The renderer on real contexts and real assets, with scenes whose picture
// is known in outline: sky above, ground below, a ball in the middle, its
// shadow under it; OSMesa and EGL drawing the same pixels.

#include "render/renderer.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "render/asset_import.hpp"
#include "io/png_io.hpp"

namespace swish::render {
namespace {

const std::string kAssets = std::string(SWISH_SOURCE_DIR) + "/assets/";

RenderAssets assets() {
  return {load_mesh(kAssets + "ball.obj"), load_mesh(kAssets + "cylinder.obj"), io::read_png(kAssets + "ball.png"),
          io::read_png(kAssets + "ground.png")};
}

struct Rgb {
  int r, g, b;
  int luma() const { return (299 * r + 587 * g + 114 * b) / 1000; }
};
Rgb at(const Image& img, int x, int y) {
  const std::uint8_t* p = img.row(y) + 4 * x;
  return {p[0], p[1], p[2]};
}

Image draw(const DrawList& list, GlBackend backend = GlBackend::kOsmesa, int samples = 4, int w = 160, int h = 120) {
  auto ctx = make_gl_context(backend);
  Renderer r(*ctx, assets(), {w, h, samples, 1024});
  return r.draw(list);
}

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
  return {MeshKind::kBall, m, Eigen::Vector3f(1, 1, 1), true};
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

TEST(PngIo, RoundTripIsExactAndLeavesNoPartFile) {
  Image img;
  img.width = 37;
  img.height = 11;
  img.rgba.resize(37 * 11 * 4);
  // Frames are opaque: alpha is not stored, and reads back as 255.
  for (std::size_t k = 0; k < img.rgba.size(); ++k) img.rgba[k] = k % 4 == 3 ? 255 : static_cast<std::uint8_t>((k * 7919) % 256);
  const std::string path = testing::TempDir() + "/swish_roundtrip.png";
  io::write_png(path, img);
  EXPECT_FALSE(std::filesystem::exists(path + ".part"));
  const Image back = io::read_png(path);
  EXPECT_EQ(back.width, 37);
  EXPECT_EQ(back.height, 11);
  EXPECT_TRUE(back.rgba == img.rgba);
  std::filesystem::remove(path);
}

// Noise does not compress: its 1.5 MB go into more than one IDAT chunk,
// and libpng must read them back as they were.
TEST(PngIo, ImagesOverOneIdatChunkRoundTrip) {
  Image img;
  img.width = 1024;
  img.height = 512;
  img.rgba.resize(std::size_t(1024) * 512 * 4);
  std::uint32_t x = 12345;
  for (std::size_t k = 0; k < img.rgba.size(); ++k) {
    x = x * 1664525u + 1013904223u;
    img.rgba[k] = k % 4 == 3 ? 255 : static_cast<std::uint8_t>(x >> 24);
  }
  const std::vector<std::uint8_t> bytes = encode_png(img);
  EXPECT_GT(bytes.size(), std::size_t(1) << 20);
  const std::string path = testing::TempDir() + "/swish_noise.png";
  io::write_png(path, img);
  EXPECT_EQ(std::filesystem::file_size(path), bytes.size());
  EXPECT_TRUE(io::read_png(path).rgba == img.rgba);
  std::filesystem::remove(path);
}

TEST(AssetImport, MissingAndBrokenMeshesAreClearErrors) {
  EXPECT_THROW(load_mesh("/nonexistent/ball.obj"), std::runtime_error);
  const std::string bad = testing::TempDir() + "/swish_bad.obj";
  { std::ofstream(bad) << "this is not a mesh\n"; }
  try {
    load_mesh(bad);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(bad), std::string::npos);
  }
  const Mesh ball = load_mesh(kAssets + "ball.obj");
  EXPECT_GT(ball.index.size(), 3000u);
  EXPECT_EQ(ball.uv.size() / 2, ball.vertices());
}

}  // namespace
}  // namespace swish::render

#include "render/image_compare.hpp"

namespace swish::render {
namespace {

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
