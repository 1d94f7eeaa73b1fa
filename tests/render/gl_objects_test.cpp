// GL objects owned like memory: a handle's object exists while the handle
// does, moves with it, and is gone after; a renderer whose construction
// fails half way leaves no object behind.

#include "render/gl_objects.hpp"

#include <gtest/gtest.h>

#include "render/renderer.hpp"
#include "tests/render/render_test_support.hpp"

namespace swish::render {
namespace {

using IsProc = GLboolean (*)(GLuint);

class GlObjects : public ::testing::Test {
 protected:
  void SetUp() override {
    try {
      ctx_ = make_gl_context(GlBackend::kOsmesa);
    } catch (const GlError& e) {
      GTEST_SKIP() << e.what();
    }
    gl_ = std::make_unique<Gl>(*ctx_);
    is_texture_ = reinterpret_cast<IsProc>(ctx_->proc("glIsTexture"));
    is_framebuffer_ = reinterpret_cast<IsProc>(ctx_->proc("glIsFramebuffer"));
    ASSERT_TRUE(is_texture_ && is_framebuffer_);
  }
  std::unique_ptr<GlContext> ctx_;
  std::unique_ptr<Gl> gl_;
  IsProc is_texture_ = nullptr, is_framebuffer_ = nullptr;
};

TEST_F(GlObjects, AnObjectLivesWithItsHandleAndMovesWithIt) {
  GLuint id = 0;
  {
    GlObject t(*gl_, GlKind::kTexture);
    id = t.id();
    gl_->BindTexture(GL_TEXTURE_2D, id);  // a texture name becomes an object when first bound
    EXPECT_TRUE(is_texture_(id));
    GlObject moved = std::move(t);
    EXPECT_EQ(t.id(), 0u);
    EXPECT_EQ(moved.id(), id);
    EXPECT_TRUE(is_texture_(id));
  }
  EXPECT_FALSE(is_texture_(id));
}

// A renderer asked for a frame larger than the GL allows fails while making
// its framebuffers, after its meshes and textures exist (each was bound, so
// each is an object glIs* sees): none of them may outlive the failure.
TEST_F(GlObjects, AFailedRendererLeavesNothingBehind) {
  const GlLimits limits = gl_limits(*ctx_);
  {
    // The check itself: a texture made and bound here is seen.
    GlObject t(*gl_, GlKind::kTexture);
    gl_->BindTexture(GL_TEXTURE_2D, t.id());
    ASSERT_TRUE(is_texture_(t.id()));
  }
  EXPECT_THROW(Renderer(*ctx_, testing_support::assets(), {limits.max_frame_side() * 2, 64, 4, 256}), GlError);
  for (GLuint id = 1; id < 256; ++id) {
    EXPECT_FALSE(is_texture_(id)) << "texture " << id << " outlived the failed renderer";
    EXPECT_FALSE(is_framebuffer_(id)) << "framebuffer " << id << " outlived the failed renderer";
  }
}

}  // namespace
}  // namespace swish::render
