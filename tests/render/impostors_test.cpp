// The impostors' quads: a string's is its length by twice its radius,
// square to the view; a knot's is centred on it, facing the eye; the shadow
// pass's face the sun; degenerate strings give none.

#include "render/impostors.hpp"

#include <gtest/gtest.h>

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
  ASSERT_EQ(out.size(), std::size_t{6 * kImpostorFloats});
  for (int k = 0; k < 6; ++k) {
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
    ASSERT_EQ(out.size(), std::size_t{6 * kImpostorFloats});
    Vec3 mean = Vec3::Zero();
    const Vec3 to = f.directional ? sun : Vec3((eye - c).normalized());
    for (int k = 0; k < 6; ++k) {
      const Vec3 p = position(out, k);
      mean += p / 6.0f;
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
  EXPECT_EQ(out.size(), std::size_t{6 * kImpostorFloats});
}

}  // namespace
}  // namespace swish::render
