// The loader: the scenes we ship, and every kind of bad input, located.

#include "scene/scene_loader.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "engine/monitor.hpp"
#include "engine/simulation.hpp"
#include "engine/state.hpp"
#include "tests/scene/scene_errors.hpp"

namespace swish {
namespace {

const std::string kScenes = std::string(SWISH_SOURCE_DIR) + "/scenes/";

using test::error_of;

const char* kMinimal = R"([simulation]
dt_s = 0.001
[net]
shape = "flat"
size_m = [1.0, 1.0]
points = [4, 4]
)";

TEST(SceneLoader, ShippedScenesLoad) {
  const Scene basket = load_scene(kScenes + "basket.toml");
  EXPECT_EQ(basket.model.n_particles(), 604u);
  EXPECT_EQ(basket.model.n_pinned(), 92u);
  EXPECT_EQ(basket.model.springs[0].stiffness_n_m, 2500.0);
  EXPECT_EQ(basket.model.springs[0].damper_n_s_m, 50.0);
  EXPECT_EQ(basket.model.dt_s, 0.001);
  EXPECT_EQ(basket.model.integrator, Integrator::kExplicitEuler);
  EXPECT_EQ(basket.model.throws.size(), 3u);
  const Scene goal = load_scene(kScenes + "goal_net.toml");
  EXPECT_EQ(goal.model.n_particles(), 1357u);
  EXPECT_EQ(goal.model.n_pinned(), 211u);
  const Scene hammock = load_scene(kScenes + "hammock.toml");
  EXPECT_EQ(hammock.model.springs[2].size(), 0u);  // bending left out
}

TEST(SceneLoader, EffectsTheSceneDoesNotNameTakeTheirDefaults) {
  // Named: as named. Not named: gravity, springs, dampers, net_ground on,
  // the rest off (no balls).
  const Scene s = load_scene_text(std::string(kMinimal) + "[effects]\nsprings = false\n", "scene.toml");
  EXPECT_TRUE(s.model.has(Effect::kGravity));
  EXPECT_FALSE(s.model.has(Effect::kSprings));
  EXPECT_TRUE(s.model.has(Effect::kDampers));
  EXPECT_TRUE(s.model.has(Effect::kNetGround));
  EXPECT_FALSE(s.model.has(Effect::kBallGround));
  EXPECT_FALSE(s.model.has(Effect::kAirDrag));
  ASSERT_EQ(s.model.forces.size(), 3u);  // gravity, dampers, net_ground: only the effects on are objects
  EXPECT_EQ(s.effect_why[static_cast<int>(Effect::kSprings)], "the scene");
  EXPECT_EQ(s.effect_why[static_cast<int>(Effect::kGravity)], "default");
  EXPECT_EQ(s.effect_why[static_cast<int>(Effect::kBallNet)], "default: no balls");
}

TEST(SceneLoader, BallContactsAreOnByDefaultWhereTheSceneHasTheirParts) {
  const std::string one = "[[throws]]\nposition_m = [0.0, 3.0, 0.0]\n";
  const Scene a = load_scene_text(std::string(kMinimal) + one, "scene.toml");
  for (Effect e : {Effect::kBallGround, Effect::kBallNet, Effect::kBallSpin}) EXPECT_TRUE(a.model.has(e));
  EXPECT_FALSE(a.model.has(Effect::kBallBall));  // one ball
  EXPECT_EQ(a.effect_why[static_cast<int>(Effect::kBallBall)], "default: one ball");
  EXPECT_FALSE(a.model.has(Effect::kBallFrame));  // corners pinned: no frame
  const std::string two = "[[throws]]\nposition_m = [0.0, 4.0, 0.0]\n";
  const Scene b = load_scene_text(std::string(kMinimal) + "pins = [\"border\"]\n" + one + two, "scene.toml");
  EXPECT_TRUE(b.model.has(Effect::kBallBall));
  EXPECT_TRUE(b.model.has(Effect::kBallFrame));
  // --set names an effect as the file does.
  const Scene c = load_scene_text(std::string(kMinimal) + one, "scene.toml", {"effects.ball_spin=false"});
  EXPECT_FALSE(c.model.has(Effect::kBallSpin));
  EXPECT_EQ(c.effect_why[static_cast<int>(Effect::kBallSpin)], "--set");
  EXPECT_TRUE(c.model.has(Effect::kGravity));
}

TEST(SceneLoader, SyntaxErrorsAreLocated) {
  const std::string e = error_of("[simulation]\ndt_s = = 0.001\n");
  EXPECT_EQ(e.rfind("scene.toml:2:", 0), 0u) << e;
}

TEST(SceneLoader, UnknownKeysSuggestTheNearestKnownKey) {
  const std::string e = error_of(std::string(kMinimal) + "particle_mas_kg = 0.2\n");
  EXPECT_EQ(e.rfind("scene.toml:7:1: ", 0), 0u) << e;
  EXPECT_NE(e.find("unknown key \"particle_mas_kg\" in [net]; did you mean \"particle_mass_kg\"?"), std::string::npos)
      << e;
  const std::string top = error_of(std::string("[simulaton]\n") + kMinimal);
  EXPECT_NE(top.find("did you mean \"simulation\""), std::string::npos) << top;
}

TEST(SceneLoader, WrongTypesAreLocated) {
  const std::string e = error_of(std::string(kMinimal) + "[balls]\nradius_m = \"big\"\n");
  EXPECT_EQ(e, "scene.toml:8:12: balls.radius_m: expected a number, found a string");
}

TEST(SceneLoader, OutOfRangeValuesAreRejected) {
  EXPECT_NE(
      error_of(std::string(kMinimal) + "particle_mass_kg = -0.2\n").find("net.particle_mass_kg: must be positive"),
      std::string::npos);
  EXPECT_NE(error_of("[simulation]\ndt_s = 0.0\n").find("simulation.dt_s: must be positive, got 0"), std::string::npos);
  EXPECT_NE(error_of("[simulation]\ndt_s = -1.0\n").find("must be positive"), std::string::npos);
  EXPECT_NE(error_of("[simulation]\ndt_s = nan\n").find("NaN is not a value"), std::string::npos);
  EXPECT_NE(error_of("[world]\nrestitution = 1.5\n").find("must be between 0 and 1"), std::string::npos);
}

TEST(SceneLoader, EmptyNetsAreRejected) {
  const std::string e = error_of("[net]\nshape = \"flat\"\nsize_m = [1.0, 1.0]\npoints = [1, 4]\n");
  EXPECT_NE(e.find("net.points: must be between 2 and 4096, got 1"), std::string::npos) << e;
  const std::string f = error_of("[net]\nfaces = []\n");
  EXPECT_NE(f.find("at least one face"), std::string::npos) << f;
  EXPECT_NE(error_of("[simulation]\ndt_s = 0.001\n").find("needs a [net] table"), std::string::npos);
}

TEST(SceneLoader, MissingFileIsAClearError) {
  try {
    load_scene("/nonexistent/scene.toml");
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/scene.toml: cannot open the scene file (does it exist?)");
  }
}

TEST(SceneLoader, SetOverridesAnyValueAndIsValidated) {
  const Scene s = load_scene(kScenes + "basket.toml",
                             {"simulation.dt_s=0.0005", "simulation.integrator=rk4", "net.shear.enabled=false",
                              "effects.air_drag=true", "world.gravity_m_s2=[0, -1.6, 0]"});
  EXPECT_EQ(s.model.dt_s, 0.0005);
  EXPECT_EQ(s.model.integrator, Integrator::kRK4);
  EXPECT_EQ(s.model.springs[1].size(), 0u);
  EXPECT_TRUE(s.model.has(Effect::kAirDrag));
  EXPECT_EQ(s.model.gravity_m_s2.y(), -1.6);

  const std::string bad = error_of(kMinimal, {"simulation.dt=0.1"});
  EXPECT_NE(bad.find("--set simulation.dt=0.1: unknown key \"dt\" in [simulation]; did you mean \"dt_s\"?"),
            std::string::npos)
      << bad;
  const std::string neg = error_of(kMinimal, {"simulation.dt_s=-1"});
  EXPECT_EQ(neg, "--set simulation.dt_s=-1: simulation.dt_s: must be positive, got -1");
  const std::string type = error_of(kMinimal, {"simulation.dt_s=fast"});
  EXPECT_EQ(type, "--set simulation.dt_s=fast: simulation.dt_s: expected a number, found a string");
  EXPECT_NE(error_of(kMinimal, {"nonsense"}).find("expected key.path=value"), std::string::npos);
  EXPECT_NE(error_of(kMinimal, {"simulation.dt_s.x=1"}).find("is a value, not a table"), std::string::npos);
}

// A float key holds integers exactly up to 2^53; past that the loader says
// so instead of reading 0 (toml++ gives no double for them).
TEST(SceneLoader, IntegersBeyondADoublesPrecisionAreRefused) {
  EXPECT_NE(error_of(kMinimal, {"world.ground_y_m=9007199254740993"}).find("no exact floating-point value"),
            std::string::npos);
  EXPECT_NE(error_of(kMinimal, {"world.gravity_m_s2=[0, -9007199254740995, 0]"}).find("world.gravity_m_s2"),
            std::string::npos);
  EXPECT_EQ(load_scene_text(kMinimal, "scene.toml", {"world.ground_y_m=-9007199254740992"}).model.ground_y_m,
            -9007199254740992.0);
}

// The message states the bound the value broke, including the cap on every
// number.
TEST(SceneLoader, RangeMessagesStateTheRealLimit) {
  EXPECT_NE(error_of(kMinimal, {"world.epsilon_m=1e301"}).find("must be at most 1e+300, got 1e+301"),
            std::string::npos);
  EXPECT_NE(error_of(kMinimal, {"world.ground_y_m=-1e305"}).find("must be at least -1e+300"), std::string::npos);
  EXPECT_NE(error_of(kMinimal, {"world.epsilon_m=-1"}).find("must be at least 0, got -1"), std::string::npos);
  EXPECT_NE(error_of(kMinimal, {"net.particle_mass_kg=0"}).find("must be positive, got 0"), std::string::npos);
}

// An error in a value a --set gave names that --set, also when the --set
// gave a table or an array of tables holding it; a --set of a whole table
// that the file has is refused.
TEST(SceneLoader, SetAddressesArrayEntriesByIndex) {
  const std::string two = std::string(kMinimal) +
                          "[[throws]]\nposition_m = [0.0, 3.0, 0.0]\n[[throws]]\ntime_s = 1.0\n"
                          "position_m = [1.0, 3.0, 0.0]\n";
  const Scene s = load_scene_text(two, "scene.toml", {"throws.1.velocity_m_s=[0,-5,0]", "throws.0.mass_kg=2"});
  ASSERT_EQ(s.model.throws.size(), 2u);
  EXPECT_EQ(s.model.throws[1].velocity_m_s, Eigen::Vector3d(0.0, -5.0, 0.0));
  EXPECT_EQ(s.model.throws[1].position_m, Eigen::Vector3d(1.0, 3.0, 0.0));  // the rest of the entry stays
  EXPECT_EQ(s.model.throws[0].mass_kg, 2.0);
  // One past the last adds an entry; a scene without any gets its first.
  EXPECT_EQ(load_scene_text(two, "scene.toml", {"throws.2.position_m=[0,4,0]"}).model.throws.size(), 3u);
  EXPECT_EQ(load_scene_text(kMinimal, "scene.toml", {"throws.0.position_m=[0,4,0]"}).model.throws.size(), 1u);
  // Errors name the --set and say what would work.
  EXPECT_NE(error_of(two, {"throws.5.time_s=1"})
                .find("--set throws.5.time_s=1: throws has 2 entries (throws.0 to "
                      "throws.1); throws.2 adds one"),
            std::string::npos);
  EXPECT_NE(error_of(two, {"throws.time_s=1"}).find("set a key of one entry, as throws.0.time_s"), std::string::npos);
  EXPECT_NE(error_of(two, {"throws.1.velocity=[0,1,0]"}).find("did you mean \"velocity_m_s\"?"), std::string::npos);
  EXPECT_NE(error_of(two, {"throws.1.time_s=-1"}).find("--set throws.1.time_s=-1: throws.1.time_s: must be"),
            std::string::npos)
      << error_of(two, {"throws.1.time_s=-1"});
}

TEST(SceneLoader, SetErrorsNameTheSet) {
  const std::string e = error_of(kMinimal, {"throws=[{time_s=-1, position_m=[0, 1, 0]}]"});
  EXPECT_EQ(e.rfind("--set throws=[{time_s=-1, position_m=[0, 1, 0]}]: throws.0.time_s", 0), 0u) << e;
  EXPECT_NE(error_of(kMinimal, {"simulation={ dt_s = -1 }"}).find("would replace the whole [simulation] table"),
            std::string::npos);
  const std::string c = error_of(kMinimal, {"camera={ fov_deg = 500 }"});
  EXPECT_EQ(c.rfind("--set camera={ fov_deg = 500 }: camera.fov_deg", 0), 0u) << c;
}

// A key with no default is required: a tie without its knots is an error at
// the tie (the fuzzer found it read an empty array).
TEST(SceneLoader, RequiredArraysAreNamed) {
  const std::string e = error_of(std::string(kMinimal) + "[[net.ties]]\nkind = \"shear\"\n");
  EXPECT_NE(e.find("net.ties.0.knots: is needed"), std::string::npos) << e;
}

// What a --set adds (a table, an entry of an array of tables) is the --set's:
// a mistake inside it names the --set, never a line of the file that does
// not hold it.
TEST(SceneLoader, WhatASetAddsIsBlamedOnTheSet) {
  const std::string two = std::string(kMinimal) + "[[throws]]\nposition_m = [0.0, 3.0, 0.0]\n";
  EXPECT_EQ(error_of(kMinimal, {"bogus.x=1"}), "--set bogus.x=1: unknown key \"bogus\"");
  EXPECT_EQ(
      error_of(kMinimal, {"render.deep.key=1"}).rfind("--set render.deep.key=1: unknown key \"deep\" in [render]", 0),
      0u)
      << error_of(kMinimal, {"render.deep.key=1"});
  EXPECT_EQ(error_of(kMinimal, {"net.structural.nonsense=2"})
                .rfind("--set net.structural.nonsense=2: unknown key \"nonsense\" in [net.structural]", 0),
            0u);
  // A new throw without its position: the --set that made the entry.
  EXPECT_EQ(error_of(two, {"throws.1.time_s=0.5"}),
            "--set throws.1.time_s=0.5: throws.1.position_m: a throw needs a position_m (or, for a shot, from_m and "
            "target_m)");
  EXPECT_EQ(error_of(kMinimal, {"throws.0.spin_rad_s=[0,0,1]"}),
            "--set throws.0.spin_rad_s=[0,0,1]: throws.0.position_m: a throw needs a position_m (or, for a shot, "
            "from_m and target_m)");
  // Two --set into one new table: the first made it.
  const std::string e = error_of(kMinimal, {"extra.a=1", "extra.b=2"});
  EXPECT_EQ(e, "--set extra.a=1: unknown key \"extra\"") << e;
  // A key the file has, set wrong: the --set, as before.
  EXPECT_EQ(error_of(kMinimal, {"net.points=[4]"}).rfind("--set net.points=[4]: net.points: expected 2 numbers", 0),
            0u);
}

// One run says every mistake of a file, each at its place, and then how many.
TEST(SceneLoader, EveryMistakeOfAFileIsSaidInOneRun) {
  const std::string text = std::string(kMinimal) +             // lines 1-6
                           "particle_mas_kg = 0.2\n"           // 7: misspelt
                           "[net.bending]\n"                   // 8
                           "stiffness_n_m = -5.0\n"            // 9: negative
                           "damper_n_s_m = \"soft\"\n"         // 10: a string
                           "[world]\n"                         // 11
                           "friction = nan\n"                  // 12: NaN
                           "[[throws]]\n"                      // 13
                           "position_m = [0.0, 3.0]\n"         // 14: two numbers
                           "[render]\n"                        // 15
                           "ball_texture = \"no/such.png\"\n"  // 16: missing file
                           "draw_knots = 1\n";                 // 17: not a boolean
  try {
    load_scene_text(text, "scene.toml");
    FAIL() << "loaded";
  } catch (const SceneError& e) {
    const std::vector<std::string> want = {
        "scene.toml:7:1: unknown key \"particle_mas_kg\" in [net]",
        "scene.toml:9:17: net.bending.stiffness_n_m: must be at least 0, got -5",
        "scene.toml:10:16: net.bending.damper_n_s_m: expected a number, found a string",
        "scene.toml:12:12: world.friction: NaN is not a value",
        "scene.toml:14:14: throws.0.position_m: expected 3 numbers, found 2",
        "scene.toml:16:16: render.ball_texture: no/such.png: no such file",
        "scene.toml:17:14: render.draw_knots: expected true or false, found an integer",
    };
    ASSERT_EQ(e.messages().size(), want.size() + 1) << e.what();
    for (const std::string& w : want)
      EXPECT_TRUE(std::any_of(e.messages().begin(), e.messages().end(),
                              [&](const std::string& m) { return m.rfind(w, 0) == 0; }))
          << w << "\n in:\n"
          << e.what();
    EXPECT_EQ(e.messages().back(), "scene.toml: 7 mistakes; nothing was run");
  }
}

// Past kMaxErrors the rest are counted, not listed.
TEST(SceneLoader, MistakesPastTheLimitAreCounted) {
  std::string text = kMinimal;
  for (int i = 0; i < 27; ++i) text += "unknown_" + std::to_string(i) + " = 1\n";
  try {
    load_scene_text(text, "scene.toml");
    FAIL() << "loaded";
  } catch (const SceneError& e) {
    ASSERT_EQ(e.messages().size(), 21u);  // twenty, then the count
    EXPECT_EQ(e.messages().back(), "scene.toml: 27 mistakes (the first 20 shown); nothing was run");
  }
}

// A mistake that the net's build would only repeat is not said again: the
// net is not built from values that were wrong.
TEST(SceneLoader, ANetWithMistakesIsNotBuiltToo) {
  try {
    load_scene_text(std::string(kMinimal) + "particle_mass_kg = -1\n[[net.ties]]\nknots = [0, 99]\n", "scene.toml");
    FAIL() << "loaded";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.messages().size(), 1u) << e.what();
  }
}

// Where a ball, or the net, starts inside what it collides with.
TEST(SceneLoader, BodiesThatStartInsideWhatTheyHitAreRefused) {
  const std::string net = std::string(kMinimal) + "origin_m = [0.0, 2.0, 0.0]\n[world]\nground_y_m = 0.0\n";
  auto ball = [](const std::string& pos, double r = 0.1, double t = 0.0) {
    return "[[throws]]\ntime_s = " + std::to_string(t) + "\nposition_m = " + pos + "\nradius_m = " + std::to_string(r) +
           "\n";
  };
  // Under the ground (y = 0 by default), partly in it, under a raised one.
  const std::string under = error_of(net + ball("[4.0, -2.0, 0.0]"));
  EXPECT_EQ(under.rfind("scene.toml:12:14: throws.0.position_m: the ball starts under the ground (its centre at y = "
                        "-2 m, radius 0.1 m, the ground at y = 0 m); its centre must be at least y = 0.1 m",
                        0),
            0u)
      << under;
  EXPECT_NE(error_of(net + ball("[1.0, 0.05, 1.0]")).find("the ball starts in the ground"), std::string::npos);
  EXPECT_NE(error_of(net + ball("[1.0, 1.55, 1.0]", 0.3), {"world.ground_y_m=1.5"})
                .find("its centre must be at least y = 1.8 m"),
            std::string::npos);
  // Resting on it, or just within the contact tolerance: fine.
  EXPECT_EQ(error_of(net + ball("[1.0, 0.1, 1.0]")), "(no error)");
  EXPECT_EQ(error_of(net + ball("[1.0, 0.095, 1.0]")), "(no error)");
  // A seeded throw under a raised ground names the thrower.
  const std::string seeded = error_of(net + "[thrower]\ncount = 2\n", {"world.ground_y_m=50"});
  EXPECT_NE(seeded.find("thrower (its throw 1 of 2): the ball starts under the ground"), std::string::npos) << seeded;
  // Two balls thrown at once into each other; at different times they may.
  const std::string pair = error_of(net + ball("[0.0, 3.0, 0.0]") + ball("[0.05, 3.0, 0.0]"));
  EXPECT_NE(pair.find("throws.1.position_m: the ball starts 0.15 m into the ball of throws.0.position_m"),
            std::string::npos)
      << pair;
  EXPECT_EQ(error_of(net + ball("[0.0, 3.0, 0.0]") + ball("[0.05, 3.0, 0.0]", 0.1, 1.0)), "(no error)");
  // The net's knots under the ground.
  EXPECT_NE(error_of(std::string(kMinimal) + "origin_m = [0.0, -1.5, 0.0]\n")
                .find("scene.toml:7:12: net.origin_m: the net's lowest knots start 0.5 m under the ground"),
            std::string::npos);
  // Without the contact, or when the scene means it, they may.
  EXPECT_EQ(error_of(net + ball("[4.0, -2.0, 0.0]"), {"effects.ball_ground=false"}), "(no error)");
  EXPECT_EQ(error_of(net + ball("[4.0, -2.0, 0.0]"), {"world.allow_start_overlaps=true"}), "(no error)");
  // A position that is itself a mistake is not judged again where its
  // default would put it; nor are the thrower's balls of a net with mistakes.
  const std::string typo = error_of(net + "[[throws]]\nposition_m = [1.0, \"up\", 1.0]\n", {"world.ground_y_m=5"});
  EXPECT_EQ(typo.find("starts"), std::string::npos) << typo;
  EXPECT_NE(typo.find("throws.0.position_m: expected a number, found a string"), std::string::npos) << typo;
  const std::string seeded_typo =
      error_of(net + "[thrower]\ncount = 2\n", {"net.particle_mass_kg=-1", "world.ground_y_m=50"});
  EXPECT_EQ(seeded_typo.find("thrower (its throw"), std::string::npos) << seeded_typo;
  // Given by --set, blamed on it.
  EXPECT_EQ(error_of(net + ball("[0.0, 3.0, 0.0]"), {"throws.0.position_m=[0,-1,0]"})
                .rfind("--set throws.0.position_m=[0,-1,0]: throws.0.position_m: the ball starts under", 0),
            0u);
}

// An asset the scene names is said missing at its key's line, in the same
// words whatever the asset.
TEST(SceneLoader, MissingAssetsAreSaidAtTheirKey) {
  for (const char* key : {"ball_mesh", "ball_texture", "frame_mesh", "ground_texture"}) {
    const std::string e = error_of(std::string(kMinimal) + "[render]\n" + key + " = \"gone/file.x\"\n");
    EXPECT_EQ(e, std::string("scene.toml:8:") + std::to_string(std::string(key).size() + 4) + ": render." + key +
                     ": gone/file.x: no such file")
        << e;
  }
  const std::string folder = error_of(std::string(kMinimal) + "[render]\nball_mesh = \"" + SWISH_SOURCE_DIR + "\"\n");
  EXPECT_NE(folder.find(": is a folder, not a file"), std::string::npos) << folder;
}

}  // namespace
}  // namespace swish

namespace swish {
namespace {

// simulation.settle_s: the run starts where the net got to hanging that
// long, bit for bit, with its velocities; throws count from there; a net
// that blows up while settling is the scene's located mistake.
TEST(SceneLoader, TheNetSettlesBeforeTimeZero) {
  const std::string hammock = std::string(kMinimal) + "pins = [\"edge_x-\", \"edge_x+\"]\n";
  const Scene plain = load_scene_text(hammock, "scene.toml");
  State s = initial_state(plain.model);
  Simulation sim(plain.model, s);
  sim.run_until(s, 0.5);
  const Scene settled = load_scene_text(hammock, "scene.toml", {"simulation.settle_s=0.5"});
  EXPECT_EQ(settled.model.rest_position_m, s.x);
  EXPECT_EQ(settled.model.start_velocity_m_s, s.v);
  const State start = initial_state(settled.model);
  EXPECT_EQ(start.t_s, 0.0);
  EXPECT_EQ(start.v, s.v);
  EXPECT_LT(start.x.row(1).minCoeff(), plain.model.rest_position_m.row(1).minCoeff() - 0.01);  // it sagged
  try {
    load_scene_text(std::string(kMinimal) + "[net.structural]\nstiffness_n_m = 1e7\n", "scene.toml",
                    {"simulation.integrator=explicit_euler", "simulation.dt_s=0.01", "simulation.settle_s=1"});
    ADD_FAILURE() << "no error";
  } catch (const InstabilityError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("while the net settled (--set simulation.settle_s=1: simulation.settle_s), "),
              std::string::npos)
        << what;
  }
}

}  // namespace
}  // namespace swish
