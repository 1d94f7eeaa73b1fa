// swish compare end to end: the real binary, the real ffmpeg and GNU
// parallel, frames read back from the video.
//
// One 2 x 2 comparison of the basket, 0.3 s at 30 fps in 320 x 180 tiles:
// rows are the structural damper (10 holds, 150 explodes under explicit
// Euler at t = 0.02 s), columns the ball's radius (0.3 and 0.8 m, so that
// every tile looks different from its neighbours).

#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/image.hpp"
#include "io/png_io.hpp"

namespace {

namespace fs = std::filesystem;
using swish::io::Image;
using swish::io::read_png;

const std::string kSwish = SWISH_BINARY;
const std::string kBasket = std::string(SWISH_SOURCE_DIR) + "/scenes/basket.toml";
constexpr int kTileW = 320, kTileH = 180, kFrames = 10;

int run(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : 255;
}

std::string output_of(const std::string& command) {
  std::string out;
  if (FILE* p = popen(command.c_str(), "r")) {
    char buf[4096];
    std::size_t n;
    while ((n = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
    pclose(p);
  }
  return out;
}

std::string text_of(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The reference's throw rule: its ball is in view within the clip's 0.3 s
// (an aimed throw takes about a second to come down into the picture).
const std::string kThrow = " --set thrower.rule=reference";
const std::string kVary = kThrow +
                          " --vary net.structural.damper_n_s_m=10,150 --vary balls.radius_m=0.3,0.8 --seconds 0.3 "
                          "--size 320x180 -q --no-cost";

struct Comparison : testing::Test {
  static std::string dir;
  static int exit_code;
  static void SetUpTestSuite() {
    std::string t = (fs::temp_directory_path() / "swish_compare_test_XXXXXX").string();
    ASSERT_NE(mkdtemp(t.data()), nullptr);
    dir = t;
    exit_code = run(kSwish + " compare " + kBasket + kVary + " -o " + dir + "/grid.mp4 --gif " + dir +
                    "/grid.gif --keep-frames " + dir + "/variants > " + dir + "/stdout.txt 2> " + dir + "/stderr.txt");
  }
  // The comparison's files stay for a look when a test failed.
  static void TearDownTestSuite() {
    if (testing::UnitTest::GetInstance()->current_test_suite()->Passed())
      fs::remove_all(dir);
    else
      std::printf("the comparison's files are in %s\n", dir.c_str());
  }
  // Video frame `n` as an image.
  static Image video_frame(const std::string& video, int n) {
    const std::string png = dir + "/video_frame_" + fs::path(video).stem().string() + std::to_string(n) + ".png";
    EXPECT_EQ(run("ffmpeg -loglevel error -y -i " + video + " -vf \"select=eq(n\\," + std::to_string(n) +
                  ")\" -vframes 1 " + png),
              0);
    return read_png(png);
  }
};
std::string Comparison::dir;
int Comparison::exit_code = -1;

// The fraction of pixels of the tile at (tx, ty) in `grid`, rows y0 to the
// tile's bottom, whose colour differs from `alone`'s by more than 48 levels in
// some channel (H.264 moves a channel by a few levels; a ball or a net that
// is not there moves it by a hundred).
double differing(const Image& grid, int tx, int ty, const Image& alone, int y0) {
  int n = 0, total = 0;
  for (int y = y0; y < kTileH - 1; ++y)
    for (int x = 0; x < kTileW - 1; ++x, ++total) {
      const std::uint8_t* g = grid.row(ty * kTileH + y) + 4 * (tx * kTileW + x);
      const std::uint8_t* a = alone.row(y) + 4 * x;
      bool off = false;
      for (int c = 0; c < 3; ++c) off |= std::abs(int(g[c]) - int(a[c])) > 48;
      n += off;
    }
  return double(n) / total;
}

// Pixels of the UNSTABLE mark's red in a tile.
int red_pixels(const Image& grid, int tx, int ty) {
  int n = 0;
  for (int y = 0; y < kTileH; ++y)
    for (int x = 0; x < kTileW; ++x) {
      const std::uint8_t* g = grid.row(ty * kTileH + y) + 4 * (tx * kTileW + x);
      n += g[0] > 200 && g[1] < 130 && g[2] < 110;
    }
  return n;
}

TEST_F(Comparison, VideoHasEveryFrameAtTheGridsSize) {
  ASSERT_EQ(exit_code, 0) << text_of(dir + "/stderr.txt");
  const std::string probe = output_of(
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=nb_read_frames,width,height,pix_fmt,codec_name -of csv=p=0 " +
      dir + "/grid.mp4");
  EXPECT_EQ(probe, "h264,640,360,yuv420p," + std::to_string(kFrames) + "\n");
  const std::string gif =
      output_of("ffprobe -v error -show_entries stream=codec_name,width,height -of csv=p=0 " + dir + "/grid.gif");
  EXPECT_EQ(gif, "gif,640,360\n");
  EXPECT_FALSE(fs::exists(dir + "/grid.mp4.part.mp4"));
}

TEST_F(Comparison, TilesMatchTheFramesEachVariantRendersAlone) {
  ASSERT_EQ(exit_code, 0) << text_of(dir + "/stderr.txt");
  const Image last = video_frame(dir + "/grid.mp4", kFrames - 1);
  ASSERT_EQ(last.width, 2 * kTileW);
  // The stable row, each radius rendered on its own by swish render.
  Image alone[2];
  const char* radius[2] = {"0.3", "0.8"};
  for (int c = 0; c < 2; ++c) {
    const std::string out = dir + "/alone_" + radius[c];
    ASSERT_EQ(run(kSwish + " render " + kBasket + kThrow +
                  " --set net.structural.damper_n_s_m=10 --set balls.radius_m=" + radius[c] +
                  " --seconds 0.3 --size 320x180 -q --force -o " + out + " > /dev/null"),
              0);
    alone[c] = read_png(out + "/frame_00009.png");
  }
  // Below the labels, each tile is its own variant's frame, and not its neighbour's.
  for (int c = 0; c < 2; ++c) {
    const double own = differing(last, c, 0, alone[c], 40), other = differing(last, c, 0, alone[1 - c], 40);
    std::printf("tile (0, %d): %.4f%% of pixels differ from its own variant, %.4f%% from its neighbour\n", c, 100 * own,
                100 * other);
    EXPECT_LT(own, 0.005) << "tile (0, " << c << ") against its own variant";
    EXPECT_GT(other, 0.015) << "tile (0, " << c << ") against its neighbour";
  }
}

TEST_F(Comparison, AnUnstableVariantIsMarkedAndTheOthersFinish) {
  ASSERT_EQ(exit_code, 0) << text_of(dir + "/stderr.txt");
  const std::string csv = text_of(dir + "/grid.csv");
  std::istringstream lines(csv);
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line.rfind("setting,row,column,status,frames_written,steps", 0), 0u) << line;
  int stable = 0, unstable = 0;
  while (std::getline(lines, line)) {
    if (line.find(",ok,10,300,") != std::string::npos) ++stable;
    if (line.find(",unstable,1,20,") != std::string::npos && line.find("Likely cause") != std::string::npos) ++unstable;
  }
  EXPECT_EQ(stable, 2) << csv;
  EXPECT_EQ(unstable, 2) << csv;
  EXPECT_NE(
      text_of(dir + "/grid.md").find("| structural damper 150 N s/m, balls radius 0.8 m | unstable at t = 0.02 s"),
      std::string::npos)
      << text_of(dir + "/grid.md");

  // Frame 0 is the exploding variants' last good frame: unmarked there, held
  // and marked UNSTABLE after; the stable row never is.
  const Image first = video_frame(dir + "/grid.mp4", 0), last = video_frame(dir + "/grid.mp4", kFrames - 1);
  for (int c = 0; c < 2; ++c) {
    std::printf("tile (1, %d): %d red pixels in frame 0, %d in frame %d\n", c, red_pixels(first, c, 1),
                red_pixels(last, c, 1), kFrames - 1);
    EXPECT_LT(red_pixels(first, c, 1), 20) << "column " << c;
    EXPECT_GT(red_pixels(last, c, 1), 300) << "column " << c;
    EXPECT_LT(red_pixels(last, c, 0), 20) << "column " << c;
    const Image held =
        read_png(dir + "/variants/" +
                 (c == 0 ? "02_structural_damper_150_balls_radius_0.3" : "03_structural_damper_150_balls_radius_0.8") +
                 "/frame_00000.png");
    // Outside the mark (the lower fifth), the held tile is still frame 0.
    EXPECT_LT(differing(last, c, 1, held, kTileH * 4 / 5), 0.002);
  }
}

// The plan's commands, run by GNU parallel, then assembled: the same video
// frames as the direct command.
TEST_F(Comparison, APlanRunByGnuParallelGivesTheSameVideo) {
  ASSERT_EQ(exit_code, 0) << text_of(dir + "/stderr.txt");
  const std::string planned = dir + "/planned";
  ASSERT_EQ(run(kSwish + " compare " + kBasket + kVary + " -o " + dir + "/planned.mp4 --plan --keep-frames " + planned +
                " > " + dir + "/plan.txt 2> /dev/null"),
            0);
  const std::string plan = text_of(dir + "/plan.txt");
  EXPECT_EQ(std::count(plan.begin(), plan.end(), '\n'), 4) << plan;
  // Two of the four explode, so parallel counts two failed jobs.
  EXPECT_EQ(run("parallel --will-cite -j 2 < " + dir + "/plan.txt > /dev/null 2>&1"), 2);
  ASSERT_EQ(run(kSwish + " compare --assemble " + planned + "/* -o " + dir + "/planned.mp4 -q --no-cost > /dev/null"),
            0);
  auto decoded = [&](const std::string& video) {
    return output_of("ffmpeg -loglevel error -i " + video + " -f rawvideo -pix_fmt rgb24 - | md5sum");
  };
  const std::string direct = decoded(dir + "/grid.mp4");
  EXPECT_EQ(direct.size(), 36u);  // "<32 hex digits>  -\n"
  EXPECT_EQ(decoded(dir + "/planned.mp4"), direct);
}

}  // namespace
