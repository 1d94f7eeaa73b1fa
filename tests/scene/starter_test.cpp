// Starter scenes: every key of the table in each, and the defaults written
// out load as the same scene as the defaults left as comments.

#include "scene/starter.hpp"

#include <gtest/gtest.h>

#include "scene/scene_keys.hpp"
#include "scene/scene_loader.hpp"
#include "tests/engine/test_models.hpp"

namespace swish {
namespace {

TEST(Starter, EveryKeyOfTheTableIsInEachStarter) {
  for (const std::string& net : starter_nets()) {
    const std::string text = starter_scene(net);
    for (const SceneKey& k : scene_keys())
      EXPECT_TRUE(text.find("\n" + k.name() + " = ") != std::string::npos ||
                  text.find("\n# " + k.name() + " = ") != std::string::npos)
          << net << ": " << k.path;
  }
}

// (The key's line is "name = ..." or "# name = ...".)
TEST(Starter, EachLoadsAndItsDefaultsWrittenOutChangeNothing) {
  for (const std::string& net : starter_nets()) {
    const Scene left = load_scene_text(starter_scene(net), net + ".toml");
    const Scene written = load_scene_text(starter_scene(net, true), net + ".toml");
    EXPECT_TRUE(left.warnings.empty()) << net << ": " << left.warnings.front();
    EXPECT_FALSE(left.model.throws.empty()) << net << " throws no ball";
    EXPECT_EQ(left.model.on, written.model.on) << net;
    EXPECT_EQ(test::hash_after(left.model, 0.05), test::hash_after(written.model, 0.05)) << net;
  }
}

TEST(Starter, AnUnknownNetNamesTheKnownOnes) {
  try {
    starter_scene("trampoline");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("box, goal, flat, hammock"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace swish
