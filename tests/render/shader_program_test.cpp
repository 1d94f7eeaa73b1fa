// Shaders as files: every embedded file is there and the programs build on
// a real context; a driver's complaint names the file and the line it is
// about, both as the log rewrite alone and through a real compile.

#include "render/shader_program.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace swish::render {
namespace {

TEST(ShaderFiles, EveryFileIsEmbeddedAsItIsOnDisk) {
  ASSERT_GE(shader_files().size(), 10u);
  for (const ShaderFile& f : shader_files()) {
    std::ifstream in(std::string(SWISH_SOURCE_DIR) + "/render/shaders/" + std::string(f.name));
    ASSERT_TRUE(in) << f.name;
    std::stringstream text;
    text << in.rdbuf();
    EXPECT_EQ(text.str(), f.text) << f.name;
  }
  EXPECT_EQ(shader_file("lighting.glsl").name, "lighting.glsl");
  EXPECT_THROW(shader_file("nonexistent.frag"), std::out_of_range);
}

// Joined: line 1 "#version", lines 2-4 the first part, 5-6 the second.
TEST(NamedLog, MesaAndOtherDriversPositionsBecomeFileAndLine) {
  const ShaderParts parts{{"lighting.glsl", "a\nb\nc\n"}, {"mesh.frag", "d\ne"}};
  EXPECT_EQ(named_log("0:6(5): error: `x' undeclared", parts), "render/shaders/mesh.frag:2:5: error: `x' undeclared");
  EXPECT_EQ(named_log("0(2) : error C0000: syntax error", parts),
            "render/shaders/lighting.glsl:1 : error C0000: syntax error");
  // Several lines; the version line, a line past the end, and text that is
  // no position, stay as they are.
  EXPECT_EQ(named_log("0:1(10): warning\n0:7(1): error\nlinker says no\n0:4(2): x", parts),
            "0:1(10): warning\n0:7(1): error\nlinker says no\nrender/shaders/lighting.glsl:3:2: x");
}

TEST(JoinedSource, PartsFollowTheVersionLineEachOnItsOwnLines) {
  const std::string s = joined_source({{"a.glsl", "float a;"}, {"b.frag", "void main() {}\n"}});
  EXPECT_EQ(s, "#version 330 core\nfloat a;\nvoid main() {}\n");
}

class ShaderProgram : public ::testing::Test {
 protected:
  void SetUp() override {
    try {
      ctx_ = make_gl_context(GlBackend::kOsmesa);
    } catch (const GlError& e) {
      GTEST_SKIP() << e.what();
    }
    gl_ = std::make_unique<Gl>(*ctx_);
  }
  std::unique_ptr<GlContext> ctx_;
  std::unique_ptr<Gl> gl_;
};

TEST_F(ShaderProgram, TheRenderersProgramsBuild) {
  for (const ProgramFiles& p : RendererPrograms{}.all()) {
    EXPECT_NE(build_program(*gl_, p.vertex, p.fragment).id(), 0u);
  }
}

// An error on the third line of the second part is reported there, on the
// driver this machine has.
TEST_F(ShaderProgram, ACompileErrorNamesTheFileAndLine) {
  const ShaderParts vertex{shader_file("sky.vert")};
  const ShaderParts fragment{shader_file("lighting.glsl"),
                             {"broken.frag", "out vec4 color;\nvoid main() {\n  color = vec4(undeclared_name);\n}\n"}};
  try {
    (void)build_program(*gl_, vertex, fragment);
    FAIL() << "a shader with an undeclared name compiled";
  } catch (const GlError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("render/shaders/broken.frag:3:"), std::string::npos) << what;
    EXPECT_NE(what.find("lighting.glsl + broken.frag"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace swish::render
