// The impostors' quads: a string's is its length by twice its radius,
// square to the view; a knot's is centred on it, facing the eye; the shadow
// pass's face the sun; degenerate strings give none.

#include "render/impostors.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

namespace swish::render {
namespace {

using Vec3 = Eigen::Vector3f;

Vec3 field(const std::vector<float>& v, int vertex, int offset) {
  const float* p = v.data() + vertex * kImpostorFloats + offset;
  return {p[0], p[1], p[2]};
}
Vec3 position(const std::vector<float>& v, int vertex) { return field(v, vertex, 0); }
Vec3 toward(const std::vector<float>& v, int vertex) { return field(v, vertex, 9); }  // e3

TEST(Impostors, AStringsQuadSpansItsLengthAndDiameterSquareToTheEye) {
  DrawList d;
  const Vec3 a(0, 0, 0), b(2, 0, 0), eye(1, 0, 5);
  d.segments.push_back({a, b, 0.05f, {1, 1, 1}});
  std::vector<float> out;
  build_impostors(d, {eye, false}, out);
  ASSERT_EQ(out.size(), std::size_t{4 * kImpostorFloats});
  for (int k = 0; k < 4; ++k) {
    const Vec3 p = position(out, k);
    // On the plane through the axis square to the view: distance 0.05 from
    // the axis, at one end or the other.
    EXPECT_NEAR(std::abs(p.y()), 0.05f, 1e-6f);
    EXPECT_NEAR(p.z(), 0.0f, 1e-6f);
    EXPECT_TRUE(std::abs(p.x()) < 1e-6f || std::abs(p.x() - 2.0f) < 1e-6f);
    // The tube's front faces the eye as seen from the string's middle, a
    // radius away from the quad (the fragment's depth comes from it).
    EXPECT_GT(toward(out, k).normalized().dot((eye - 0.5f * (a + b)).normalized()), 0.9999f);
    EXPECT_NEAR(toward(out, k).norm(), 0.05f, 1e-6f);
  }
}

TEST(Impostors, AKnotsQuadIsCentredOnItAndFacesTheEyeOrTheSun) {
  DrawList d;
  const Vec3 c(1, 2, 3), eye(4, 6, 3), sun = Vec3(-0.4f, 1.0f, -0.3f).normalized();
  d.knots.push_back({c, 0.1f, {1, 0, 0}});
  std::vector<float> out;
  for (const Facing& f : {Facing{eye, false}, Facing{sun, true}}) {
    build_impostors(d, f, out);
    ASSERT_EQ(out.size(), std::size_t{4 * kImpostorFloats});
    Vec3 mean = Vec3::Zero();
    const Vec3 to = f.directional ? sun : Vec3((eye - c).normalized());
    for (int k = 0; k < 4; ++k) {
      const Vec3 p = position(out, k);
      mean += p / 4.0f;
      EXPECT_NEAR((p - c).norm(), 0.1f * std::sqrt(2.0f), 1e-5f);  // a corner of a square of side 0.2
      EXPECT_NEAR((p - c).dot(to), 0.0f, 1e-5f);
      EXPECT_GT(toward(out, k).normalized().dot(to), 0.9999f);
      EXPECT_NEAR(toward(out, k).norm(), 0.1f, 1e-6f);
    }
    EXPECT_LT((mean - c).norm(), 1e-5f);
  }
}

TEST(Impostors, ZeroLengthAndEndOnStringsGiveNoQuad) {
  DrawList d;
  const Vec3 eye(0, 0, 10);
  d.segments.push_back({{1, 1, 1}, {1, 1, 1}, 0.05f, {1, 1, 1}});  // zero length
  d.segments.push_back({{0, 0, 0}, {0, 0, 1}, 0.05f, {1, 1, 1}});  // along the view
  d.segments.push_back({{0, 0, 0}, {1, 0, 0}, 0.05f, {1, 1, 1}});  // seen side on
  std::vector<float> out{1, 2, 3};                                 // cleared first
  build_impostors(d, {eye, false}, out);
  EXPECT_EQ(out.size(), std::size_t{4 * kImpostorFloats});
}

// The quads' triangles cover each quad once, both turning the way its
// corners run (so both face the viewer, as the quad does).
TEST(Impostors, EachQuadsTwoTrianglesCoverItFacingAsItsCorners) {
  DrawList d;
  const Vec3 eye(1, 0, 5);
  d.segments.push_back({{0, 0, 0}, {2, 0, 0}, 0.05f, {1, 1, 1}});
  d.knots.push_back({{1, 2, 0}, 0.1f, {1, 0, 0}});
  std::vector<float> out;
  EXPECT_EQ(build_impostors(d, {eye, false}, out), 1u);  // the one knot's quad
  const std::vector<std::uint32_t> index = quad_triangles(2);
  ASSERT_EQ(index.size(), 12u);
  for (int q = 0; q < 2; ++q) {
    const Vec3 c0 = position(out, 4 * q), c1 = position(out, 4 * q + 1), c2 = position(out, 4 * q + 2),
               c3 = position(out, 4 * q + 3);
    const Vec3 quad_normal = (c1 - c0).cross(c2 - c1) + (c3 - c2).cross(c0 - c3);  // twice the quad's area
    Vec3 sum = Vec3::Zero();
    for (int t = 0; t < 2; ++t) {
      const std::uint32_t* tri = index.data() + 6 * q + 3 * t;
      for (int k = 0; k < 3; ++k) EXPECT_EQ(tri[k] / 4, static_cast<std::uint32_t>(q));
      const Vec3 a = position(out, static_cast<int>(tri[0])), b = position(out, static_cast<int>(tri[1])),
                 c = position(out, static_cast<int>(tri[2]));
      const Vec3 n = (b - a).cross(c - a);
      EXPECT_GT(n.dot(quad_normal), 0.0f);
      sum += n;
    }
    EXPECT_LT((sum - quad_normal).norm(), 1e-6f * quad_normal.norm());
    EXPECT_GT(quad_normal.dot(eye - c0), 0.0f);
  }
}

}  // namespace
}  // namespace swish::render
