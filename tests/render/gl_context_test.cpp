// Choosing the GL backend: the names, and auto taking OSMesa where it is
// installed (tests/cli/gl_auto_test.sh covers auto without it, which needs a
// process that never loaded OSMesa).

#include "render/gl_context.hpp"

#include <gtest/gtest.h>

#include <string>

namespace swish::render {
namespace {

TEST(GlBackendNames, ParseAndNameRoundTrip) {
  for (const GlBackend b : {GlBackend::kAuto, GlBackend::kOsmesa, GlBackend::kEgl})
    EXPECT_EQ(parse_gl_backend(gl_backend_name(b)), b);
  EXPECT_STREQ(gl_backend_name(GlBackend::kAuto), "auto");
}

TEST(GlBackendNames, UnknownNameListsTheChoices) {
  try {
    parse_gl_backend("OSMesa");
    FAIL() << "accepted OSMesa";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("auto, osmesa or egl"), std::string::npos) << e.what();
  }
}

TEST(GlContextChoice, AutoTakesOsmesaWhereItIsInstalled) {
  std::unique_ptr<GlContext> osmesa;
  try {
    osmesa = make_gl_context(GlBackend::kOsmesa);
  } catch (const GlError& e) {
    GTEST_SKIP() << e.what();
  }
  osmesa.reset();
  const auto ctx = make_gl_context(GlBackend::kAuto);
  EXPECT_EQ(ctx->backend(), GlBackend::kOsmesa);
  EXPECT_TRUE(ctx->fallback_reason.empty()) << ctx->fallback_reason;
  EXPECT_NE(ctx->proc("glGetString"), nullptr);
}

TEST(GlContextChoice, EachContextSaysItsBackend) {
  try {
    EXPECT_EQ(make_gl_context(GlBackend::kEgl)->backend(), GlBackend::kEgl);
  } catch (const GlError& e) {
    GTEST_SKIP() << e.what();
  }
}

}  // namespace
}  // namespace swish::render
