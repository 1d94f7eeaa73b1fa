// The key table: complete, self-consistent, and what the loader reads
// through; suggestions for misspelt keys; warnings for keys a net's shape
// ignores.

#include "scene/scene_keys.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "scene/scene_loader.hpp"
#include "tests/scene/scene_errors.hpp"

namespace swish {
namespace {

using test::error_of;

const char* kFlat = "[net]\nshape = \"flat\"\nsize_m = [1.0, 1.0]\npoints = [4, 4]\n";

TEST(SceneKeys, EveryKeyIsOnceInAKnownSectionWithAMeaning) {
  std::set<std::string> sections, paths;
  for (const SceneSection& s : scene_sections()) sections.insert(s.path);
  for (const SceneKey& k : scene_keys()) {
    EXPECT_TRUE(sections.count(k.section())) << k.path;
    EXPECT_TRUE(paths.insert(k.path).second) << k.path << " twice";
    EXPECT_FALSE(k.meaning.empty()) << k.path;
    EXPECT_TRUE(!k.default_toml().empty() || !k.default_note.empty()) << k.path << " says nothing of its default";
  }
  EXPECT_GT(paths.size(), 90u);
}

TEST(SceneKeys, EveryDefaultIsInItsOwnRange) {
  for (const SceneKey& k : scene_keys()) {
    if (const double* v = std::get_if<double>(&k.def)) {
      EXPECT_TRUE(k.range.contains(*v)) << k.path;
    }
    if (const int* v = std::get_if<int>(&k.def)) {
      EXPECT_TRUE(*v >= k.lo && *v <= k.hi) << k.path;
    }
    if (const auto* v = std::get_if<Eigen::Vector3d>(&k.def)) {
      for (double e : *v) EXPECT_TRUE(k.range.contains(e)) << k.path;
    }
    if (const auto* v = std::get_if<std::string>(&k.def); v && k.type == KeyType::kChoice) {
      EXPECT_NE(std::find(k.choices.begin(), k.choices.end(), *v), k.choices.end()) << k.path;
    }
    if (const auto* v = std::get_if<std::vector<std::string>>(&k.def)) {
      for (const auto& e : *v) EXPECT_NE(std::find(k.choices.begin(), k.choices.end(), e), k.choices.end()) << k.path;
    }
  }
}

// Writing every default out changes nothing: the table's defaults are the
// loader's. (A box net: its shape's defaults are the table's values.)
TEST(SceneKeys, EveryDefaultWrittenOutLoadsAsLeftOut) {
  std::string text;
  for (const SceneSection& s : scene_sections()) {
    if (s.path.find("[]") != std::string::npos) continue;
    text += "[" + s.path + "]\n";
    for (const SceneKey& k : scene_keys())
      if (k.section() == s.path && !k.default_toml().empty()) text += k.name() + " = " + k.default_toml() + "\n";
  }
  text += "[[throws]]\nposition_m = [0.0, 3.0, 0.0]\n";
  const Scene written = load_scene_text(text, "scene.toml");
  // (A [thrower] table, even empty, throws: its count defaults to 1.)
  const Scene left_out = load_scene_text("[net]\n[thrower]\n[[throws]]\nposition_m = [0.0, 3.0, 0.0]\n", "scene.toml");
  EXPECT_EQ(written.model.rest_position_m, left_out.model.rest_position_m);
  EXPECT_EQ(written.model.on, left_out.model.on);
  EXPECT_EQ(written.model.dt_s, left_out.model.dt_s);
  EXPECT_EQ(written.model.integrator, left_out.model.integrator);
  EXPECT_EQ(written.model.gravity_m_s2, left_out.model.gravity_m_s2);
  EXPECT_EQ(written.model.springs[1].stiffness_n_m, left_out.model.springs[1].stiffness_n_m);
  EXPECT_EQ(written.model.throws[0].radius_m, left_out.model.throws[0].radius_m);
  EXPECT_EQ(written.view.eye_m, left_out.view.eye_m);
  EXPECT_EQ(written.view.knot_color, left_out.view.knot_color);
  EXPECT_EQ(written.model.monitor.energy_every_steps, left_out.model.monitor.energy_every_steps);
  EXPECT_EQ(written.duration_s, left_out.duration_s);
}

TEST(SceneKeys, ArrayEntriesAreFoundByIndex) {
  EXPECT_EQ(canonical_key_path("throws.12.velocity_m_s"), "throws[].velocity_m_s");
  EXPECT_EQ(canonical_key_path("net.ties.0.kind"), "net.ties[].kind");
  ASSERT_NE(find_scene_key("throws.3.spin_rad_s"), nullptr);
  EXPECT_EQ(find_scene_key("throws.3.spin_rad_s")->unit, "rad/s");
  EXPECT_EQ(find_scene_key("net.stiffness_n_m"), nullptr);
}

TEST(SceneKeys, MisspeltKeysFindTheirNameWithOrWithoutTheUnit) {
  EXPECT_EQ(suggest_key("net.structural", "stifness"), "stiffness_n_m");
  EXPECT_EQ(suggest_key("net.bending", "dampr_n_s_m"), "damper_n_s_m");
  EXPECT_EQ(suggest_key("throws.0", "velocity"), "velocity_m_s");
  EXPECT_EQ(suggest_key("", "simulaton"), "simulation");
  EXPECT_EQ(suggest_key("net", "structurl"), "structural");
  // In the wrong section: the key where it belongs.
  EXPECT_EQ(suggest_key("world", "integrator"), "simulation.integrator");
  EXPECT_EQ(suggest_key("world", "colour_of_the_sky"), "");
}

TEST(SceneKeys, TheFileLoaderSuggestsAsSetDoes) {
  const std::string e = error_of(std::string(kFlat) + "[net.structural]\nstifness = 10.0\n");
  EXPECT_NE(e.find("scene.toml:6:1: unknown key \"stifness\" in [net.structural]; did you mean \"stiffness_n_m\"?"),
            std::string::npos)
      << e;
  const std::string moved = error_of(std::string("[world]\ndt_s = 0.01\n") + kFlat);
  EXPECT_NE(moved.find("did you mean \"simulation.dt_s\"?"), std::string::npos) << moved;
}

TEST(SceneKeys, KeysTheShapeIgnoresWarnAndDoNotFail) {
  const Scene flat =
      load_scene_text(std::string(kFlat) + "faces = [\"x-\"]\n[frame]\nleg_extension_m = 2.0\n", "scene.toml");
  ASSERT_EQ(flat.warnings.size(), 2u);
  EXPECT_EQ(flat.warnings[0], "scene.toml:5:9: net.faces does nothing on a flat net (box nets only); ignored");
  EXPECT_NE(flat.warnings[1].find("scene.toml:7:19: frame.leg_extension_m does nothing on a flat net"),
            std::string::npos)
      << flat.warnings[1];
  // Still checked: a bad face is an error on any net.
  EXPECT_NE(error_of(std::string(kFlat) + "faces = [\"top\"]\n").find("\"top\" is not one of"), std::string::npos);
  const Scene box = load_scene_text("[net]\nfaces = [\"y-\"]\n[frame]\nleg_extension_m = 2.0\n", "scene.toml");
  EXPECT_TRUE(box.warnings.empty());
}

TEST(SceneKeys, DescribeListsASectionAndRefusesAnUnknownOne) {
  const std::string t = describe_keys("net.structural");
  EXPECT_NE(t.find("stiffness_n_m  number (N/m) = 2500.0"), std::string::npos) << t;
  EXPECT_EQ(t.find("[net.shear]"), std::string::npos) << t;
  EXPECT_NE(describe_keys("throws").find("[throws[]]"), std::string::npos);
  EXPECT_NE(describe_keys("net").find("[net.ties[]]"), std::string::npos);
  EXPECT_THROW(describe_keys("nets"), std::invalid_argument);
  const std::string all = describe_keys("");
  for (const SceneKey& k : scene_keys()) EXPECT_NE(all.find("  " + k.name() + " "), std::string::npos) << k.path;
}

}  // namespace
}  // namespace swish
