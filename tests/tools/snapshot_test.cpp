// tools/snapshot: the state files and how far states are apart, the
// manifest and its errors, JUnit, the verdicts (which of picture and physics
// changed) on synthetic frames, and the baseline and report folders'
// updates.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "io/frame_files.hpp"
#include "io/png_io.hpp"
#include "io/text_io.hpp"
#include "scene/scene_error.hpp"
#include "tools/snapshot/baseline_folder.hpp"
#include "tools/snapshot/junit.hpp"
#include "tools/snapshot/manifest.hpp"
#include "tools/snapshot/state_copy.hpp"
#include "tools/snapshot/verdict.hpp"

namespace swish::snapshot {
namespace {

namespace fs = std::filesystem;

StateCopy some_state(int knots, int balls, double shift = 0.0) {
  StateCopy c;
  c.t_s = 0.5;
  c.knots.resize(3, knots);
  for (int k = 0; k < knots; ++k) c.knots.col(k) << 0.1 * k + shift, 1.0 / (k + 3), -0.25 * k;
  c.balls = Eigen::Matrix3Xd::Constant(3, balls, 0.75);
  c.orientations = Eigen::Matrix4Xd::Zero(4, balls);
  if (balls > 0) c.orientations.row(0).setOnes();
  return c;
}

struct TempDir {
  fs::path path = fs::temp_directory_path() / ("swish-snapshot-test-" + std::to_string(::getpid()));
  TempDir() {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
  std::string str(const std::string& name = "") const { return name.empty() ? path.string() : (path / name).string(); }
};

io::Image flat(std::uint8_t v, int w = 32, int h = 24) {
  io::Image img;
  img.width = w;
  img.height = h;
  img.rgba.assign(static_cast<std::size_t>(w) * h * 4, v);
  for (std::size_t p = 3; p < img.rgba.size(); p += 4) img.rgba[p] = 255;
  return img;
}

TEST(StateCopy, TheFileGivesBackEveryBit) {
  const TempDir dir;
  const StateCopy c = some_state(7, 2);
  write_state_copy(dir.str("s.state"), c);
  EXPECT_EQ(fs::file_size(dir.str("s.state")), 24u + 8u * (3 * 7 + 7 * 2));
  const StateCopy r = read_state_copy(dir.str("s.state"));
  EXPECT_EQ(r.t_s, c.t_s);
  EXPECT_TRUE(r.knots == c.knots);
  EXPECT_TRUE(r.balls == c.balls);
  EXPECT_TRUE(r.orientations == c.orientations);
  const State s = drawable_state(r);
  EXPECT_TRUE(s.x == c.knots);
  EXPECT_EQ(s.v.cols(), 7);
  EXPECT_EQ(s.v.norm(), 0.0);
  EXPECT_EQ(s.bw.cols(), 2);
}

TEST(StateCopy, ShortOrForeignFilesAreRefusedNamingTheFile) {
  const TempDir dir;
  std::vector<char> bytes = encode_state_copy(some_state(5, 1));
  bytes.pop_back();
  io::write_file_whole(dir.str("short.state"), bytes.data(), bytes.size());
  io::write_text_whole(dir.str("png.state"), "\x89PNG not a state");
  try {
    read_state_copy(dir.str("short.state"));
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("short.state: 199 bytes where 5 knots and 1 balls take 200"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(read_state_copy(dir.str("png.state")), std::runtime_error);
  EXPECT_THROW(read_state_copy(dir.str("none.state")), std::runtime_error);
}

TEST(StateCopy, DisplacementIsTheLargestKnotsAndEachBalls) {
  const StateCopy base = some_state(6, 2);
  StateCopy now = base;
  now.knots.col(4) += Eigen::Vector3d(0.003, 0.004, 0.0);  // 5 mm
  now.knots.col(1) += Eigen::Vector3d(0.0, 0.0, -0.001);   // 1 mm
  now.balls.col(1) += Eigen::Vector3d(0.0, 0.012, 0.0);    // 12 mm
  const Displacement d = displacement(base, now);
  EXPECT_TRUE(d.same_counts);
  EXPECT_NEAR(d.largest_knot_m, 0.005, 1e-15);
  EXPECT_EQ(d.largest_knot, 4);
  ASSERT_EQ(d.ball_m.size(), 2u);
  EXPECT_EQ(d.ball_m[0], 0.0);
  EXPECT_NEAR(d.ball_m[1], 0.012, 1e-15);
  EXPECT_NEAR(d.largest_m(), 0.012, 1e-15);
  EXPECT_EQ(describe(d, base, now), "largest knot displacement 5.0 mm (knot 4), ball 0 moved 0 mm, ball 1 moved 12 mm");
  const StateCopy other = some_state(9, 2), fewer_balls = some_state(6, 1);
  EXPECT_EQ(describe(displacement(base, other), base, other), "the net has 9 knots, the baseline's 6");
  EXPECT_EQ(describe(displacement(base, fewer_balls), base, fewer_balls),
            "1 balls are in the scene, 2 in the baseline's");
}

TEST(StateCopy, LengthsReadAsPeopleWriteThem) {
  EXPECT_EQ(length_text(0.0), "0 mm");
  EXPECT_EQ(length_text(0.0031), "3.1 mm");
  EXPECT_EQ(length_text(0.012), "12 mm");
  EXPECT_EQ(length_text(4e-5), "40 \u00b5m");
  EXPECT_EQ(length_text(1.2), "1.20 m");
}

Manifest some_manifest() {
  Manifest m;
  m.swish_version = "0.1.0";
  m.scene_file = "../scenes/basket.toml";
  m.scene_hash = "0123456789abcdef";
  m.set = {"camera.eye_m=[8,6,8]", "world.rest_speed_m_s=0.06"};
  m.width = 320;
  m.height = 180;
  m.fps = 30;
  m.samples = 4;
  m.gl_renderer = "llvmpipe \"quoted\"";
  m.gl_version = "4.5";
  m.masks = {{1, 2, 3, 4}};
  m.frames = {{4, 0.133, 0xfeb1fd2747eefba6ULL, "frame_00004.state", {{"frame_00004.png", "r", "v", 0x1ULL}}},
              {150, 5.0, 0x0ULL, "frame_00150.state", {}}};
  return m;
}

TEST(Manifest, JsonGivesBackEveryField) {
  const Manifest m = some_manifest();
  const Manifest r = parse_manifest(manifest_json(m), "manifest.json");
  EXPECT_EQ(r.swish_version, m.swish_version);
  EXPECT_EQ(r.scene_file, m.scene_file);
  EXPECT_EQ(r.scene_hash, m.scene_hash);
  EXPECT_EQ(r.set, m.set);
  EXPECT_EQ(std::tie(r.width, r.height, r.fps, r.samples), std::tie(m.width, m.height, m.fps, m.samples));
  EXPECT_EQ(r.gl_renderer, m.gl_renderer);
  ASSERT_EQ(r.masks.size(), 1u);
  EXPECT_EQ(std::tie(r.masks[0].x, r.masks[0].y, r.masks[0].width, r.masks[0].height),
            std::tie(m.masks[0].x, m.masks[0].y, m.masks[0].width, m.masks[0].height));
  ASSERT_EQ(r.frames.size(), 2u);
  EXPECT_EQ(r.frames[0].state_hash, 0xfeb1fd2747eefba6ULL);
  EXPECT_EQ(r.frames[0].t_s, 0.133);
  EXPECT_EQ(r.frames[0].images[0].file, "frame_00004.png");
  EXPECT_EQ(r.frames[0].images[0].state_hash, 1u);
  EXPECT_EQ(r.frame(150)->state_file, "frame_00150.state");
  EXPECT_EQ(r.frame(7), nullptr);
  EXPECT_EQ(hash_text(0xabcULL), "0x0000000000000abc");
}

// parse_manifest's message, or "" when it parses.
std::string error_of(const std::string& text) {
  try {
    parse_manifest(text, "b/manifest.json");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(Manifest, ErrorsSayWhereAndWhat) {
  std::string text = manifest_json(some_manifest());
  auto with = [&](const std::string& from, const std::string& to) {
    std::string t = text;
    t.replace(t.find(from), from.size(), to);
    return t;
  };
  EXPECT_EQ(error_of(with("\"fps\": 30", "\"fps\": \"30\"")),
            "b/manifest.json: fps: expected an integer, found \"30\"");
  EXPECT_EQ(error_of(with("\"state_hash\": \"0xfeb1fd2747eefba6\"", "\"state_hash\": \"feb1\"")),
            "b/manifest.json: frames[0].state_hash: expected 0x and 16 hex digits, found \"feb1\"");
  EXPECT_EQ(error_of(with("\"t_s\": 5.0,", "")), "b/manifest.json: frames[1].t_s: missing");
  EXPECT_EQ(
      error_of(with("\"format\": 1", "\"format\": 2")).rfind("b/manifest.json: format 2: this swish reads format 1", 0),
      0u);
  EXPECT_EQ(error_of(with("\"width\": 3,", "\"width\": 0,")),
            "b/manifest.json: masks[0]: x and y must be at least 0, width and height above 0");
  const std::string syntax = error_of(with("\"fps\": 30,", "\"fps\": 30,,"));
  EXPECT_EQ(syntax.rfind("b/manifest.json:", 0), 0u) << syntax;
  EXPECT_NE(syntax.find(":1"), std::string::npos) << syntax;  // a line and a column
  EXPECT_EQ(error_of("[1, 2]"), "b/manifest.json: expected a JSON object");
  // A number past a double's range: the parser's out_of_range, not its parse_error.
  const std::string huge = error_of(with("\"fps\": 30", "\"fps\": 1e99999"));
  EXPECT_EQ(huge.rfind("b/manifest.json: ", 0), 0u) << huge;
  EXPECT_NE(huge.find("number overflow"), std::string::npos) << huge;
  // Names, not paths: a manifest cannot send a run to read or remove files elsewhere.
  EXPECT_EQ(error_of(with("\"frame_00150.state\"", "\"../../etc/passwd\"")),
            "b/manifest.json: frames[1].state: expected a name such as frame_00015.state, found \"../../etc/passwd\"");
  EXPECT_EQ(error_of(with("\"file\": \"frame_00004.png\"", "\"file\": \"/tmp/x.png\"")),
            "b/manifest.json: frames[0].images[0].file: expected a name such as frame_00015.png, found \"/tmp/x.png\"");
}

TEST(Manifest, FileHashIsFnv1a64OfTheBytes) {
  const TempDir dir;
  io::write_text_whole(dir.str("a"), "a");
  io::write_text_whole(dir.str("empty"), "");
  EXPECT_EQ(file_hash(dir.str("a")), "af63dc4c8601ec8c");
  EXPECT_EQ(file_hash(dir.str("empty")), "cbf29ce484222325");
  EXPECT_THROW(file_hash(dir.str("none")), std::runtime_error);
}

TEST(Junit, OneTestcasePerFrameWithEscapedFailures) {
  const std::string xml = junit_xml(
      "swish snapshot <b>", {{"frame 4", true, "ok", "", 0.25}, {"frame 7", false, "a & \"b\" < c", "", 1.0}}, 1.25);
  EXPECT_NE(xml.find("<testsuite name=\"swish snapshot &lt;b&gt;\" tests=\"2\" failures=\"1\""), std::string::npos)
      << xml;
  EXPECT_NE(xml.find("<testcase classname=\"swish snapshot &lt;b&gt;\" name=\"frame 4\" time=\"0.250\">"),
            std::string::npos);
  EXPECT_NE(xml.find("<failure message=\"a &amp; &quot;b&quot; &lt; c\" type=\"snapshot\">"), std::string::npos) << xml;
  EXPECT_EQ(xml_escape(std::string("a\x01z\n")), "az\n");
}

// A judge whose drawing of a baseline state gives `redrawn`.
struct JudgeRig {
  io::Image redrawn = flat(100);
  int draws = 0;
  Judge judge(double physics_tolerance = -1.0, std::string cause = "the renderer changed") {
    return Judge(
        render::Tolerance{}, {}, physics_tolerance,
        [this](const StateCopy&) {
          ++draws;
          return redrawn;
        },
        std::move(cause));
  }
};

TEST(Verdict, SameStateOtherPixelsIsTheRenderer) {
  JudgeRig rig;
  Judge j = rig.judge();
  const StateCopy s = some_state(4, 1);
  const std::vector<Candidate> base = {{"frame_00004.png", flat(100)}};
  const Verdict same = j.judge(4, flat(100), s, 42, base, BaselineState{42, s});
  EXPECT_TRUE(same.pass);
  EXPECT_EQ(same.physics, Physics::kIdentical);
  EXPECT_EQ(same.line.rfind("ok against frame_00004.png (0% of pixels beyond 0.02", 0), 0u) << same.line;
  const Verdict v = j.judge(5, flat(140), s, 42, base, BaselineState{42, s});
  EXPECT_FALSE(v.pass);
  EXPECT_EQ(v.line.rfind("FAIL simulation identical; pixels differ: the renderer changed: 100% of pixels", 0), 0u)
      << v.line;
  EXPECT_EQ(rig.draws, 0);  // nothing to draw again when the state is the baseline's
  Judge noted = rig.judge(-1.0, "the picture changed (the scene's camera or looks, or the renderer)");
  EXPECT_NE(noted.judge(5, flat(140), s, 42, base, BaselineState{42, s}).line.find("the picture changed"),
            std::string::npos);
}

TEST(Verdict, OtherStateSaysFromWhichFrameHowFarAndWhetherTheRendererChanged) {
  JudgeRig rig;
  Judge j = rig.judge();
  const StateCopy base = some_state(4, 1), moved = some_state(4, 1, 0.002);
  const std::vector<Candidate> cands = {{"frame_00003.png", flat(100)}};
  // Frame 3 moved 2 mm and looks the same: passes, saying so.
  const Verdict v3 = j.judge(3, flat(100), moved, 2, cands, BaselineState{1, base});
  EXPECT_TRUE(v3.pass);
  EXPECT_NE(v3.line.find("; simulation differs from frame 3: largest knot displacement 2.0 mm (knot "),
            std::string::npos)
      << v3.line;
  // Frame 5 looks different; its baseline's state drawn now is the baseline.
  const Verdict v5 = j.judge(5, flat(180), moved, 2, cands, BaselineState{1, base});
  EXPECT_FALSE(v5.pass);
  EXPECT_NE(v5.line.find("FAIL simulation differs from frame 3 on; here: largest knot displacement 2.0 mm"),
            std::string::npos)
      << v5.line;
  EXPECT_NE(v5.line.find("the baseline's state drawn now matches frame_00003.png: the renderer did not change"),
            std::string::npos);
  // ... or is not: the renderer changed as well.
  rig.redrawn = flat(120);
  const Verdict v6 = j.judge(6, flat(180), moved, 2, cands, BaselineState{1, base});
  EXPECT_NE(v6.line.find("the baseline's state drawn now differs from frame_00003.png too"), std::string::npos)
      << v6.line;
  EXPECT_NE(v6.line.find("the renderer changed as well"), std::string::npos);
}

TEST(Verdict, PhysicsToleranceLetsACloseStatePassWhenItsBaselineDrawsTheSame) {
  JudgeRig rig;
  const StateCopy base = some_state(4, 1), moved = some_state(4, 1, 0.002);
  const std::vector<Candidate> cands = {{"frame_00008.png", flat(100)}};
  Judge loose = rig.judge(0.003);
  const Verdict ok = loose.judge(8, flat(180), moved, 2, cands, BaselineState{1, base});
  EXPECT_TRUE(ok.pass) << ok.line;
  EXPECT_EQ(ok.physics, Physics::kWithinTolerance);
  EXPECT_EQ(ok.line.rfind("ok: simulation within 3.0 mm of the baseline's (largest knot displacement 2.0 mm", 0), 0u)
      << ok.line;
  rig.redrawn = flat(120);
  EXPECT_FALSE(loose.judge(8, flat(180), moved, 2, cands, BaselineState{1, base}).pass);
  rig.redrawn = flat(100);
  Judge tight = rig.judge(0.001);
  const Verdict beyond = tight.judge(8, flat(180), moved, 2, cands, BaselineState{1, base});
  EXPECT_FALSE(beyond.pass);
  EXPECT_NE(beyond.line.find("simulation differs from frame 8 beyond 1.0 mm: largest"), std::string::npos)
      << beyond.line;
}

TEST(Verdict, AlternativesWithoutAManifestAndWithoutImages) {
  JudgeRig rig;
  Judge j = rig.judge();
  const StateCopy s = some_state(3, 0);
  const std::vector<Candidate> cands = {{"frame_00002.png", flat(10)}, {"frame_00002_1.png", flat(200)}};
  const Verdict alt = j.judge(2, flat(200), s, 9, cands, std::nullopt);
  EXPECT_TRUE(alt.pass);
  EXPECT_EQ(alt.against, "frame_00002_1.png");
  const Verdict legacy = j.judge(2, flat(90), s, 9, cands, std::nullopt);
  EXPECT_EQ(legacy.line.rfind("FAIL simulation not compared (the baseline has no manifest", 0), 0u) << legacy.line;
  EXPECT_EQ(legacy.against, "frame_00002.png");  // the closer of the two
  EXPECT_EQ(j.judge(2, flat(90), s, 9, {}, std::nullopt).line, "FAIL no baseline image");
  const Verdict no_file = j.judge(2, flat(90), s, 9, cands, BaselineState{1, std::nullopt});
  EXPECT_NE(no_file.line.find("the baseline's state file is missing"), std::string::npos) << no_file.line;
}

TEST(BaselineFolder, AnUpdateReplacesAndRemovesOnlyWhatItOwns) {
  const TempDir dir;
  for (const char* name : {"frame_00004.png", "frame_00004_1.png", "frame_00004_2.png", "frame_00009.png",
                           "frame_00009.state", "renderer.txt", "README.md"})
    io::write_text_whole(dir.str(name), "old");
  Manifest next = some_manifest();
  {
    BaselineUpdate gone(dir.str(), next, BaselineUpdate::Mode::kReplace);
    gone.add(4, flat(50), some_state(3, 0), 7);
  }  // never committed: the folder as it was
  EXPECT_FALSE(fs::exists(dir.str(".update")));
  EXPECT_EQ(io::read_text(dir.str("frame_00004.png")), "old");
  EXPECT_FALSE(fs::exists(dir.str("manifest.json")));

  BaselineUpdate up(dir.str(), next, BaselineUpdate::Mode::kReplace);
  EXPECT_EQ(up.add(4, flat(50), some_state(3, 0), 7), "baseline written");
  const std::vector<std::string> removed = up.commit();
  EXPECT_EQ(removed, (std::vector<std::string>{"frame_00004_1.png", "frame_00004_2.png", "frame_00009.png",
                                               "frame_00009.state", "renderer.txt"}));
  EXPECT_TRUE(fs::exists(dir.str("README.md")));
  EXPECT_EQ(io::read_png(dir.str("frame_00004.png")).rgba, flat(50).rgba);
  const Manifest m = *read_manifest(dir.str());
  ASSERT_EQ(m.frames.size(), 1u);
  EXPECT_EQ(m.frames[0].state_hash, 7u);
  EXPECT_EQ(m.masks.size(), 1u);  // the masks carry over
  EXPECT_EQ(image_files(dir.str(), 4), std::vector<std::string>{"frame_00004.png"});

  // An alternative takes the next free number; a frame without a baseline gets one.
  io::write_text_whole(dir.str("frame_00004_1.png"), "by hand");
  BaselineUpdate alt(dir.str(), m, BaselineUpdate::Mode::kAddAlternative);
  EXPECT_EQ(alt.add(4, flat(60), some_state(3, 0), 8), "alternative frame_00004_2.png added");
  EXPECT_EQ(alt.add(4, flat(50), some_state(3, 0), 7, "frame_00004.png"), "matches frame_00004.png, nothing added");
  EXPECT_EQ(alt.add(12, flat(70), some_state(3, 0), 9), "baseline written");
  EXPECT_TRUE(alt.commit().empty());
  EXPECT_EQ(image_files(dir.str(), 4),
            (std::vector<std::string>{"frame_00004.png", "frame_00004_1.png", "frame_00004_2.png"}));
  const Manifest after = *read_manifest(dir.str());
  EXPECT_EQ(after.frame(4)->images.size(), 2u);
  EXPECT_EQ(after.frame(12)->state_file, "frame_00012.state");
}

TEST(BaselineFolder, AReportFolderIsReplacedButNeverEmptiedOfOthersFiles) {
  const TempDir dir;
  const std::string report = dir.str("r");
  replace_report_folder("--report", report);
  EXPECT_TRUE(fs::is_directory(report));
  fs::create_directories(report + "/actual");
  for (const char* name : {"frame_00001.png", "summary.txt", "actual/frame_00001.png"})
    io::write_text_whole(report + "/" + name, "x");
  replace_report_folder("--report", report);
  EXPECT_TRUE(fs::is_empty(report));
  io::write_text_whole(report + "/notes.md", "mine");
  try {
    replace_report_folder("--report", report);
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("holds notes.md, which is not a snapshot report's"), std::string::npos);
  }
  EXPECT_EQ(io::read_text(report + "/notes.md"), "mine");
  io::write_text_whole(dir.str("file"), "x");
  EXPECT_THROW(replace_report_folder("--report", dir.str("file")), SceneError);
}

}  // namespace
}  // namespace swish::snapshot
