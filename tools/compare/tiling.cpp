#include "tools/compare/tiling.hpp"

#include <stdlib.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>

#include "engine/limits.hpp"
#include "io/ffmpeg.hpp"
#include "io/frame_files.hpp"
#include "io/process.hpp"
#include "io/text_io.hpp"
#include "io/video_format.hpp"
#include "render/caption.hpp"
#include "scene/scene_error.hpp"
#include "tools/compare/labels.hpp"

namespace swish::cli::compare {

namespace {

namespace fs = std::filesystem;

// The font for the labels (fonts-dejavu-core); ffmpeg's fontconfig default otherwise.
std::string font_option() {
  const std::string f = render::label_font_file();
  return f.empty() ? "" : "fontfile='" + f + "':";
}

// A temporary folder, removed with its contents when it goes out of scope.
struct TempDir {
  std::string path;
  std::unique_ptr<io::RemovedOnDeath> guard;  // removes it should swish be killed
  // Its path goes into ffmpeg's filter script unquoted-safe: a $TMPDIR with
  // characters the filter syntax uses falls back to /tmp.
  TempDir() {
    std::string base = fs::temp_directory_path().string();
    if (base.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789/._-") !=
        std::string::npos)
      base = "/tmp";
    std::string t = base + "/swish-compare-XXXXXX";
    if (!mkdtemp(t.data())) throw std::runtime_error("cannot make a temporary folder in " + base);
    path = t;
    guard = std::make_unique<io::RemovedOnDeath>(std::vector<std::string>{path});
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

// Runs ffmpeg with `args` into `out` (its /dev/fd/3), `in` its /dev/fd/4
// when given, reporting "frame=N" from its -progress file. Throws with
// ffmpeg's complaint on failure, io::Stopped on Ctrl-C.
void run_ffmpeg(const std::vector<std::string>& args, const std::string& work, const std::string& what,
                const std::function<void(int)>& frames_done, const io::WholeFile& out,
                const io::WholeFile* in = nullptr) {
  io::FfmpegJob job;
  job.args = args;
  job.output_fd = out.fd();
  job.input_fd = in ? in->fd() : -1;
  job.progress_file = work + "/progress.txt";
  job.frames_done = frames_done;
  job.stop = [] { return swish::stop_requested() != 0; };
  io::run_ffmpeg(job, "swish compare", what);
}

// The frames the video runs for. The results must be alike in size, fps
// and first frame, or their tiles would not line up.
int common_length(const std::vector<Result>& results) {
  if (results.empty()) throw SceneError("--assemble: no variant folders given");
  const Result& a = results[0];
  int total = 1;
  for (const Result& r : results) {
    if (r.run.fps != a.run.fps || r.run.width != a.run.width || r.run.height != a.run.height ||
        r.run.first_frame != a.run.first_frame)
      throw SceneError(r.dir + ": rendered at " + std::to_string(r.run.width) + "x" + std::to_string(r.run.height) +
                       ", " + std::to_string(r.run.fps) + " fps from frame " + std::to_string(r.run.first_frame) +
                       ", unlike " + a.dir + " (" + std::to_string(a.run.width) + "x" + std::to_string(a.run.height) +
                       ", " + std::to_string(a.run.fps) + " fps from frame " + std::to_string(a.run.first_frame) + ")");
    total = std::max({total, r.run.frames_expected, r.run.frames_written});
  }
  return total;
}

// The text drawn on a tile (its label, its cost, the UNSTABLE mark), each
// read by ffmpeg from a file in the work folder, so that no text needs
// escaping for the filter syntax.
class Captions {
 public:
  Captions(std::string work, int w, int h)
      : work_(std::move(work)),
        w_(w),
        size_(std::max(9, static_cast<int>(std::lround(h / 18.0)))),
        margin_(std::max(3, size_ / 3)),
        font_(font_option()) {}

  // A file in the work folder holding `text`; its path.
  std::string file(const std::string& name, const std::string& text) const {
    const std::string path = work_ + "/" + name;
    std::ofstream(path) << text;
    return path;
  }

  // The drawtext filters for tile k, each after a comma.
  std::string of(const Result& r, std::size_t k, bool cost) const {
    const std::string n = std::to_string(k);
    std::string chain = "," + label(file("label" + n, r.label), fit(r.label, size_), "white",
                                    "x=" + std::to_string(margin_) + ":y=" + std::to_string(margin_), "");
    if (cost)
      // A run stopped in its first steps has no cost worth a figure: its
      // wall time is the start-up's.
      chain += "," +
               label(file("cost" + n, r.run.status == "ok" ? cost_text(r.run.simulation_ms_per_simulated_s())
                                                           : "stopped after " + std::to_string(r.run.steps) + " steps"),
                     size_ * 4 / 5, "0xd8d8d8",
                     "x=" + std::to_string(margin_) + ":y=" + std::to_string(margin_ + size_ * 3 / 2), "");
    if (r.run.status != "ok") {
      const std::string mark =
          (r.run.status == "unstable" ? "UNSTABLE at t = " : "STOPPED at t = ") + fixed(r.run.simulated_s, 3) + " s";
      chain +=
          "," + label(file("mark" + n, mark), fit(mark, size_ * 3 / 2), "0xff5040", "x=(w-text_w)/2:y=(h-text_h)/2",
                      ":enable='gte(n," + std::to_string(r.run.frames_written) + ")'");
    }
    return chain;
  }

 private:
  // A font size no larger than `px` at which `text` fits the tile's width
  // (DejaVu Sans Bold averages about 0.62 em a character).
  int fit(const std::string& text, int px) const {
    return std::max(
        6, std::min(px,
                    static_cast<int>(0.92 * w_ / (0.62 * static_cast<double>(std::max<std::size_t>(1, text.size()))))));
  }
  std::string label(const std::string& file, int px, const std::string& color, const std::string& where,
                    const std::string& extra) const {
    return "drawtext=" + font_ + "textfile='" + file + "':expansion=none:fontsize=" + std::to_string(px) +
           ":fontcolor=" + color + ":box=1:boxcolor=black@0.6:boxborderw=" + std::to_string(std::max(2, px / 4)) + ":" +
           where + extra;
  }

  std::string work_;
  int w_, size_, margin_;
  std::string font_;
};

// The format `out`'s extension names (checked before any work).
const io::VideoFormat& video_format_of(const std::string& out) {
  const io::VideoFormat* f = io::video_format_for(out);
  if (f == nullptr) throw std::logic_error("compare: " + out + " is not a video file name");
  return *f;
}

// Runs ffmpeg on `args` (the inputs and the filter graph) into `out`, and
// the GIF from it when asked. Both are unnamed files (io::WholeFile) while
// ffmpeg writes them, named when both are whole: a failure or a kill -9
// leaves neither, nor replaces an earlier run's.
void encode(std::vector<std::string> args, const std::string& work, const std::string& out, const std::string& gif,
            int total, const io::VideoSettings& video, const std::function<void(int, int)>& progress) {
  io::WholeFile video_file(out);
  args.insert(args.end(), {"-map", "[out]", "-frames:v", std::to_string(total)});
  const io::VideoOutput output = io::video_output(video_format_of(out), video);
  args.insert(args.end(), output.args.begin(), output.args.end());
  args.emplace_back("/dev/fd/3");
  run_ffmpeg(
      args, work, out,
      [&](int done) {
        if (progress) progress(done, total);
      },
      video_file);
  if (!gif.empty()) {
    io::WholeFile gif_file(gif);
    run_ffmpeg({"-i", "/dev/fd/4", "-filter_complex",
                "[0:v]split[a][b];[a]palettegen=stats_mode=diff[p];[b][p]paletteuse=dither=bayer:bayer_scale=3", "-f",
                "gif", "/dev/fd/3"},
               work, gif, {}, gif_file, &video_file);
    gif_file.commit();
  }
  video_file.commit();
  if (progress) progress(total, total);
}

}  // namespace

void assemble(const std::vector<Result>& results, int rows, int columns, const std::string& out, const std::string& gif,
              bool cost, io::VideoSettings video, const std::function<void(int, int)>& progress) {
  const int total = common_length(results);
  const Result& a = results[0];
  const int w = a.run.width, h = a.run.height;
  TempDir work;
  const Captions captions(work.path, w, h);
  std::vector<std::string> args;
  std::string graph;
  std::vector<const Result*> at(static_cast<std::size_t>(rows * columns), nullptr);
  for (const Result& r : results) at[static_cast<std::size_t>(r.row * columns + r.column)] = &r;
  int inputs = 0;
  const std::string blank = "color=c=0x262626:s=" + std::to_string(w) + "x" + std::to_string(h) +
                            ":r=" + std::to_string(a.run.fps) + ",trim=end_frame=" + std::to_string(total);
  for (std::size_t k = 0; k < at.size(); ++k) {
    const Result* r = at[k];
    std::string chain;
    if (r && r->run.frames_written > 0) {
      std::string pattern = r->dir;
      std::size_t p = 0;
      while ((p = pattern.find('%', p)) != std::string::npos) pattern.insert(p, "%"), p += 2;
      args.insert(args.end(), {"-framerate", std::to_string(r->run.fps), "-start_number",
                               std::to_string(r->run.first_frame), "-i", pattern + "/" + io::kFrameFilePattern});
      chain = "[" + std::to_string(inputs++) + ":v]trim=end_frame=" + std::to_string(r->run.frames_written) +
              ",setpts=PTS-STARTPTS";
      if (total > r->run.frames_written)
        chain += ",tpad=stop_mode=clone:stop=" + std::to_string(total - r->run.frames_written);
    } else {
      chain = blank;
    }
    // A thin dark line along the tile's right and bottom edges parts it from its neighbours.
    if (columns > 1 || rows > 1)
      chain += ",drawbox=x=iw-1:y=0:w=1:h=ih:color=0x181818:t=fill,drawbox=x=0:y=ih-1:w=iw:h=1:color=0x181818:t=fill";
    if (r) chain += captions.of(*r, k, cost);
    graph += chain + "[t" + std::to_string(k) + "];\n";
  }
  if (at.size() == 1) {
    graph += "[t0]null";
  } else {
    for (std::size_t k = 0; k < at.size(); ++k) graph += "[t" + std::to_string(k) + "]";
    graph += "xstack=inputs=" + std::to_string(at.size()) + ":layout=";
    for (std::size_t k = 0; k < at.size(); ++k)
      graph += (k ? "|" : "") + std::to_string(static_cast<int>(k) % columns * w) + "_" +
               std::to_string(static_cast<int>(k) / columns * h);
  }
  video.fps = a.run.fps;
  graph += "," + io::video_output(video_format_of(out), video).filter + "[out]\n";
  args.insert(args.end(), {"-filter_complex_script", captions.file("graph.txt", graph)});
  encode(std::move(args), work.path, out, gif, total, video, progress);
}

}  // namespace swish::cli::compare
