// Meshes through assimp: the shipped ball loads with its texture
// coordinates; a missing or broken file is an error naming it.

#include "render/asset_import.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <stdexcept>

#include "tests/render/render_test_support.hpp"

namespace swish::render {
namespace {

using testing_support::kAssets;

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
