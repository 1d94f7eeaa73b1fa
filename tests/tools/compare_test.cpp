// The comparison's plan and layout, without rendering: --vary parsing, the
// variants and their labels, the commands as shell lines, and how
// --assemble places folders it is given.

#include <gtest/gtest.h>

#include "scene/scene_error.hpp"
#include "tools/compare/layout.hpp"
#include "tools/compare/plan.hpp"
#include "tools/compare/results.hpp"
#include "tools/compare/tables.hpp"

namespace swish::cli::compare {
namespace {

TEST(ParseVary, SplitsValuesAtCommasOutsideBrackets) {
  const Vary v = parse_vary("camera.eye_m = [8, 6, 8],[5,4,5] , [1,2,3]");
  EXPECT_EQ(v.key, "camera.eye_m");
  EXPECT_EQ(v.values, (std::vector<std::string>{"[8, 6, 8]", "[5,4,5]", "[1,2,3]"}));
  EXPECT_EQ(parse_vary("simulation.integrator=rk4").values, std::vector<std::string>{"rk4"});
}

TEST(ParseVary, BadInputNamesTheVary) {
  for (const char* bad : {"nokey", "=1,2", "a.b=", "a.b=1,,2", "a.b=1,2,1", "a.b= , "}) {
    try {
      parse_vary(bad);
      FAIL() << bad;
    } catch (const SceneError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(std::string("--vary ") + bad + ": ", 0), 0u) << e.what();
    }
  }
}

TEST(Variants, EveryCombinationTheFirstVaryChangingSlowest) {
  const std::vector<Variant> v = variants({"thrower.count=1"}, {parse_vary("simulation.integrator=explicit_euler,rk4"),
                                                                parse_vary("simulation.dt_s=0.001,0.004,0.01")});
  ASSERT_EQ(v.size(), 6u);
  EXPECT_EQ(v[0].set, (std::vector<std::string>{"thrower.count=1", "simulation.integrator=explicit_euler",
                                                "simulation.dt_s=0.001"}));
  EXPECT_EQ(v[5].set,
            (std::vector<std::string>{"thrower.count=1", "simulation.integrator=rk4", "simulation.dt_s=0.01"}));
  EXPECT_EQ(v[0].label, "explicit Euler, dt 0.001 s");
  EXPECT_EQ(v[4].label, "RK4, dt 0.004 s");
  EXPECT_EQ(v[4].name, "04_integrator_rk4_dt_0.004");
}

TEST(Variants, LabelsSayWhatChangedInWords) {
  // With the unit; a name several sections have, with its section.
  EXPECT_EQ(variants({}, {parse_vary("net.structural.damper_n_s_m=150")})[0].label, "structural damper 150 N s/m");
  EXPECT_EQ(variants({}, {parse_vary("balls.mass_kg=2")})[0].label, "balls mass 2 kg");
  EXPECT_EQ(variants({}, {parse_vary("world.wind_m_s=[0,6,0]")})[0].label, "wind [0,6,0] m/s");
  EXPECT_EQ(variants({}, {parse_vary("monitor.energy_every_steps=5")})[0].label, "energy every steps 5");
  // The case: structural stiffness and shear damper, told by section.
  const auto two =
      variants({}, {parse_vary("net.structural.stiffness_n_m=2500"), parse_vary("net.shear.damper_n_s_m=5")});
  EXPECT_EQ(two[0].label, "structural stiffness 2500 N/m, shear damper 5 N s/m");
  // An entry of [[throws]].
  EXPECT_EQ(variants({}, {parse_vary("throws.0.velocity_m_s=[0,-6,0]")})[0].label, "throw 0 velocity [0,-6,0] m/s");
  EXPECT_EQ(variants({}, {parse_vary("effects.ball_spin=false")})[0].label, "ball spin off");
  EXPECT_EQ(variants({}, {parse_vary("simulation.integrator=\"implicit_euler\"")})[0].label, "implicit Euler");
  // Two keys with one short name are told apart by their table.
  const auto both = variants({}, {parse_vary("net.shear.damper_n_s_m=5"), parse_vary("net.bending.damper_n_s_m=2")});
  EXPECT_EQ(both[0].label, "shear damper 5 N s/m, bending damper 2 N s/m");
  EXPECT_EQ(both[0].name, "00_shear_damper_5_bending_damper_2");
}

TEST(ShellLine, QuotesWhatTheShellWouldChangeAndNothingElse) {
  EXPECT_EQ(shell_line({"/usr/bin/swish", "render", "--set", "a.b=1"}), "/usr/bin/swish render --set a.b=1");
  EXPECT_EQ(shell_line({"x", "camera.eye_m=[8, 6, 8]", "it's", ""}), "x 'camera.eye_m=[8, 6, 8]' 'it'\\''s' ''");
}

TEST(RenderCommand, WritesFramesAndSummaryIntoTheVariantsFolder) {
  RenderSpec spec;
  spec.swish = "/bin/swish";
  spec.scene = "/s/basket.toml";
  spec.seconds = 0.5;
  spec.size = "160x90";
  spec.gl = "osmesa";
  const Variant v = variants({}, {parse_vary("thrower.seed=3")})[0];
  EXPECT_EQ(shell_line(render_command(spec, v, "/out/00_seed_3")),
            "/bin/swish render /s/basket.toml --set thrower.seed=3 --seconds 0.5 --fps 30 --size 160x90 --samples 4 "
            "--gl osmesa -q --force --label 'seed 3' -o /out/00_seed_3 --summary /out/00_seed_3/summary.json");
}

Result result(const std::string& dir, std::vector<std::pair<std::string, std::string>> set, std::string label = "") {
  Result r;
  r.dir = dir;
  r.settings = std::move(set);
  r.run.label = std::move(label);
  return r;
}

TEST(Layout, RowsForTheFirstSettingThatDiffersColumnsForTheRest) {
  std::vector<Result> r = {
      result("a", {{"k", "1"}, {"d", "10"}, {"i", "ee"}}), result("b", {{"k", "1"}, {"d", "10"}, {"i", "rk4"}}),
      result("c", {{"k", "1"}, {"d", "50"}, {"i", "ee"}}), result("d", {{"k", "1"}, {"d", "50"}, {"i", "rk4"}}),
      result("e", {{"k", "1"}, {"d", "90"}, {"i", "ee"}})};
  const auto [rows, columns] = layout(r);
  EXPECT_EQ(rows, 3);
  EXPECT_EQ(columns, 2);
  EXPECT_EQ(r[3].row, 1);
  EXPECT_EQ(r[3].column, 1);
  EXPECT_EQ(r[4].row, 2);
  EXPECT_EQ(r[4].column, 0);
  EXPECT_EQ(r[1].label, "d 10, i rk4");  // k is common: not in the label
}

TEST(Layout, OneSettingMakesARowAndGivenLabelsWin) {
  std::vector<Result> r = {result("a", {{"x.damper_n_s_m", "10"}}, "damper 10, RK4"),
                           result("b", {{"x.damper_n_s_m", "50"}}, "damper 50, RK4")};
  const auto [rows, columns] = layout(r);
  EXPECT_EQ(rows, 1);
  EXPECT_EQ(columns, 2);
  EXPECT_EQ(r[1].column, 1);
  EXPECT_EQ(r[1].label, "damper 50, RK4");
  std::vector<Result> plain = {result("a", {{"x.damper_n_s_m", "10"}})};
  layout(plain);
  EXPECT_EQ(plain[0].label, "a");  // nothing differs: the folder's name
}

TEST(Layout, TheSameSettingsTwiceIsAnError) {
  std::vector<Result> r = {result("a", {{"d", "1"}, {"i", "x"}}), result("b", {{"d", "2"}, {"i", "x"}}),
                           result("c", {{"d", "1"}, {"i", "x"}})};
  EXPECT_THROW(layout(r), SceneError);
}

}  // namespace
}  // namespace swish::cli::compare
