#include "tools/compare/compare.hpp"

#include <stdlib.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "engine/limits.hpp"
#include "engine/model.hpp"
#include "io/ffmpeg.hpp"
#include "io/process.hpp"
#include "io/text_io.hpp"
#include "scene/scene_error.hpp"

namespace swish::cli::compare {

namespace fs = std::filesystem;

namespace {

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t"), b = s.find_last_not_of(" \t");
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

// The key's last part without its unit: "net.structural.damper_n_s_m" -> "damper".
std::string short_name(const std::string& key, int parts = 1) {
  std::vector<std::string> p;
  std::stringstream ss(key);
  for (std::string x; std::getline(ss, x, '.');) p.push_back(x);
  std::string last = p.empty() ? key : p.back();
  for (const char* unit : {"_n_s_m", "_n_m", "_m_s2", "_m_s", "_kg", "_deg", "_s", "_m"}) {
    const std::string u(unit);
    if (last.size() > u.size() && last.compare(last.size() - u.size(), u.size(), u) == 0) {
      last.resize(last.size() - u.size());
      break;
    }
  }
  std::string name = last;
  for (int k = 2; k <= parts && static_cast<int>(p.size()) >= k; ++k) name = p[p.size() - k] + " " + name;
  std::replace(name.begin(), name.end(), '_', ' ');
  return name;
}

std::string unquote(const std::string& v) {
  if (v.size() >= 2 && (v.front() == '"' || v.front() == '\'') && v.back() == v.front()) return v.substr(1, v.size() - 2);
  return v;
}

// How a setting reads on a tile: "RK4", "damper 150", "ball spin off".
std::string describe(const std::string& key, const std::string& value, int parts) {
  const std::string v = unquote(value);
  if (short_name(key) == "integrator")
    for (int i = 0; i < kIntegratorCount; ++i)
      if (v == integrator_name(static_cast<Integrator>(i))) return integrator_label(static_cast<Integrator>(i));
  if (v == "true") return short_name(key, parts) + " on";
  if (v == "false") return short_name(key, parts) + " off";
  return short_name(key, parts) + " " + v;
}

std::string folder_part(const std::string& s) {
  std::string out;
  for (const char c : s) out += std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' ? c : '_';
  return out;
}

std::pair<std::string, std::string> split_set(const std::string& s) {
  const auto eq = s.find('=');
  return {s.substr(0, eq), eq == std::string::npos ? "" : s.substr(eq + 1)};
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (const char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::string cost_text(double ms_per_s) {
  return (ms_per_s >= 100 ? fixed(ms_per_s, 0) : fixed(ms_per_s, 1)) + " ms per simulated s";
}

// The font for the labels (fonts-dejavu-core); ffmpeg's fontconfig default otherwise.
std::string font_option() {
  for (const char* f : {"/usr/share/fonts/truetype/dejavu/DejaVuSans-Bold.ttf",
                        "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"})
    if (fs::exists(f)) return std::string("fontfile='") + f + "':";
  return "";
}

// A temporary folder, removed with its contents when it goes out of scope.
struct TempDir {
  std::string path;
  // Its path goes into ffmpeg's filter script unquoted-safe: a $TMPDIR with
  // characters the filter syntax uses falls back to /tmp.
  TempDir() {
    std::string base = fs::temp_directory_path().string();
    if (base.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789/._-") != std::string::npos)
      base = "/tmp";
    std::string t = base + "/swish-compare-XXXXXX";
    if (!mkdtemp(t.data())) throw std::runtime_error("cannot make a temporary folder in " + base);
    path = t;
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

// Runs ffmpeg with `args`, reporting "frame=N" from its -progress file.
// Throws with ffmpeg's complaint on failure, io::Stopped on Ctrl-C.
void run_ffmpeg(const std::vector<std::string>& args, const std::string& work, const std::string& what,
                const std::function<void(int)>& frames_done) {
  io::FfmpegJob job;
  job.args = args;
  job.progress_file = work + "/progress.txt";
  job.frames_done = frames_done;
  job.stop = [] { return swish::stop_requested() != 0; };
  io::run_ffmpeg(job, "swish compare", what);
}

}  // namespace

Vary parse_vary(const std::string& spec) {
  const std::string where = "--vary " + spec;
  const auto eq = spec.find('=');
  if (eq == std::string::npos || trim(spec.substr(0, eq)).empty())
    throw SceneError(where + ": expected key.path=value1,value2,...");
  Vary v;
  v.key = trim(spec.substr(0, eq));
  // Values split at commas outside brackets, so that arrays ([8, 6, 8]) can vary too.
  std::string current;
  int depth = 0;
  const std::string list = spec.substr(eq + 1);
  if (trim(list).empty()) throw SceneError(where + ": no values to vary over (expected key.path=value1,value2,...)");
  for (std::size_t k = 0; k <= list.size(); ++k) {
    const char c = k < list.size() ? list[k] : ',';
    if (c == '[') ++depth;
    if (c == ']') --depth;
    if (c == ',' && depth <= 0) {
      const std::string value = trim(current);
      if (value.empty()) throw SceneError(where + ": an empty value in the list");
      if (std::find(v.values.begin(), v.values.end(), value) != v.values.end())
        throw SceneError(where + ": the value " + value + " is given twice");
      v.values.push_back(value);
      current.clear();
    } else {
      current += c;
    }
  }
  return v;
}

std::vector<Variant> variants(const std::vector<std::string>& base_set, const std::vector<Vary>& varies) {
  // Two varied keys with one short name ("damper") read by their table too.
  std::map<std::string, int> short_count;
  for (const Vary& v : varies) ++short_count[short_name(v.key)];
  std::vector<Variant> out(1, Variant{base_set, "", ""});
  for (const Vary& v : varies) {
    std::vector<Variant> next;
    for (const Variant& done : out)
      for (const std::string& value : v.values) {
        Variant x = done;
        x.set.push_back(v.key + "=" + value);
        const int parts = short_count[short_name(v.key)] > 1 ? 2 : 1;
        x.label += (x.label.empty() ? "" : ", ") + describe(v.key, value, parts);
        x.name += "_" + folder_part(short_name(v.key, parts)) + "_" + folder_part(unquote(value));
        next.push_back(x);
      }
    out = std::move(next);
  }
  for (std::size_t k = 0; k < out.size(); ++k) {
    char index[24];
    std::snprintf(index, sizeof index, "%02zu", k);
    out[k].name = index + out[k].name;
  }
  return out;
}

std::vector<std::string> render_command(const RenderSpec& spec, const Variant& v, const std::string& dir) {
  std::vector<std::string> a = {spec.swish, "render", spec.scene};
  for (const std::string& s : v.set) {
    a.push_back("--set");
    a.push_back(s);
  }
  if (spec.seconds >= 0) {
    std::ostringstream s;
    s << spec.seconds;
    a.insert(a.end(), {"--seconds", s.str()});
  }
  a.insert(a.end(), {"--fps", std::to_string(spec.fps), "--size", spec.size, "--samples", std::to_string(spec.samples),
                     "--gl", spec.gl, "-q", "--force", "--label", v.label, "-o", dir, "--summary", dir + "/summary.json"});
  return a;
}

std::string shell_line(const std::vector<std::string>& argv) {
  std::string line;
  for (const std::string& a : argv) {
    if (!line.empty()) line += ' ';
    const bool plain = !a.empty() && a.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                                         "0123456789_-./=:,+@%") == std::string::npos;
    if (plain) {
      line += a;
      continue;
    }
    line += '\'';
    for (const char c : a) line += c == '\'' ? std::string("'\\''") : std::string(1, c);
    line += '\'';
  }
  return line;
}

Result read_result(const std::string& dir) {
  const std::string path = dir + "/summary.json";
  std::ifstream in(path);
  if (!in) throw SceneError(dir + ": no summary.json (is it a folder `swish render --summary` wrote, and did it finish?)");
  Result r;
  r.dir = dir;
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    for (const auto& s : j.at("set")) r.set.push_back(split_set(s.get<std::string>()));
    r.status = j.at("status");
    r.message = j.at("message");
    r.given_label = j.value("label", "");
    r.fps = j.at("fps");
    r.width = j.at("width");
    r.height = j.at("height");
    r.first = j.at("first_frame");
    r.expected = j.at("frames_expected");
    r.written = j.at("frames_written");
    r.steps = j.at("steps");
    r.simulated_s = j.at("simulated_s");
    r.wall_s = j.at("wall_s");
    r.ms_per_simulated_s = j.at("simulation_ms_per_simulated_s");
    r.energy_j = j.at("final_energy_j");
  } catch (const nlohmann::json::exception& e) {
    throw SceneError(path + ": not a summary swish render wrote: " + e.what());
  }
  return r;
}

std::pair<int, int> layout(std::vector<Result>& results) {
  // Every key any result sets, in order of first appearance; each result's
  // value for it (the last --set wins, "" if unset).
  std::vector<std::string> keys;
  std::vector<std::map<std::string, std::string>> values(results.size());
  for (std::size_t i = 0; i < results.size(); ++i)
    for (const auto& [k, v] : results[i].set) {
      if (std::find(keys.begin(), keys.end(), k) == keys.end()) keys.push_back(k);
      values[i][k] = v;
    }
  std::vector<std::string> varied;
  for (const std::string& k : keys) {
    std::set<std::string> seen;
    for (auto& m : values) seen.insert(m[k]);
    if (seen.size() > 1) varied.push_back(k);
  }
  if (varied.empty()) {
    if (results.size() > 1) {
      for (std::size_t i = 0; i < results.size(); ++i) {
        results[i].label = results[i].given_label.empty() ? fs::path(results[i].dir).filename().string()
                                                           : results[i].given_label;
        results[i].row = 0;
        results[i].column = static_cast<int>(i);
      }
      return {1, static_cast<int>(results.size())};
    }
    if (!results.empty())
      results[0].label = results[0].given_label.empty() ? fs::path(results[0].dir).filename().string()
                                                        : results[0].given_label;
    return {1, 1};
  }
  // Two varied keys with one short name ("damper") read by their table too.
  std::map<std::string, int> short_count;
  for (const std::string& k : varied) ++short_count[short_name(k)];
  auto text = [&](const std::string& k, const std::string& v) { return describe(k, v, short_count[short_name(k)] > 1 ? 2 : 1); };

  std::vector<std::string> row_values, column_values;
  std::map<std::pair<int, int>, std::size_t> cell;
  for (std::size_t i = 0; i < results.size(); ++i) {
    std::string label, row = values[i][varied[0]], column;
    for (std::size_t k = 0; k < varied.size(); ++k) {
      const std::string& v = values[i][varied[k]];
      label += (k ? ", " : "") + text(varied[k], v);
      if (k > 0) column += (k > 1 ? "\n" : "") + v;
    }
    if (varied.size() == 1) std::swap(row, column);  // one setting: a single row
    auto index_of = [](std::vector<std::string>& list, const std::string& v) {
      auto it = std::find(list.begin(), list.end(), v);
      if (it == list.end()) it = list.insert(list.end(), v);
      return static_cast<int>(it - list.begin());
    };
    results[i].label = results[i].given_label.empty() ? label : results[i].given_label;
    results[i].row = index_of(row_values, row);
    results[i].column = index_of(column_values, column);
    const auto [it, fresh] = cell.emplace(std::pair{results[i].row, results[i].column}, i);
    if (!fresh)
      throw SceneError(results[it->second].dir + " and " + results[i].dir + ": the same settings (" + label +
                       "); give each variant once");
  }
  return {static_cast<int>(row_values.size()), static_cast<int>(column_values.size())};
}

std::string markdown_table(const std::vector<Result>& results) {
  std::string md =
      "| setting | outcome | steps | simulated s | wall s | simulation ms per simulated s | final energy J |\n"
      "| --- | --- | ---: | ---: | ---: | ---: | ---: |\n";
  for (const Result& r : results) {
    std::string outcome = r.status == "ok" ? "stable" : r.status;
    if (!r.message.empty()) outcome = r.message.rfind(r.status, 0) == 0 ? r.message : outcome + ": " + r.message;
    std::string escaped;
    for (const char c : outcome) escaped += c == '|' ? std::string("\\|") : std::string(1, c);
    md += "| " + r.label + " | " + escaped + " | " + std::to_string(r.steps) + " | " + fixed(r.simulated_s, 3) +
          " | " + fixed(r.wall_s, 2) + " | " + fixed(r.ms_per_simulated_s, 1) + " | " + fixed(r.energy_j, 1) + " |\n";
  }
  return md;
}

void write_tables(const std::vector<Result>& results, const std::string& csv, const std::string& md) {
  std::string c =
      "setting,row,column,status,frames_written,steps,simulated_s,wall_s,simulation_ms_per_simulated_s,"
      "final_energy_j,message,folder\n";
  for (const Result& r : results) {
    std::ostringstream line;
    line.precision(10);
    line << csv_field(r.label) << ',' << r.row << ',' << r.column << ',' << r.status << ',' << r.written << ','
         << r.steps << ',' << r.simulated_s << ',' << r.wall_s << ',' << r.ms_per_simulated_s << ',' << r.energy_j
         << ',' << csv_field(r.message) << ',' << csv_field(r.dir) << '\n';
    c += line.str();
  }
  io::write_text_whole(csv, c);
  io::write_text_whole(md, markdown_table(results));
}

void assemble(const std::vector<Result>& results, int rows, int columns, const std::string& out,
              const std::string& gif, bool cost, const std::function<void(int, int)>& progress) {
  if (results.empty()) throw SceneError("--assemble: no variant folders given");
  const Result& a = results[0];
  int total = 1;
  for (const Result& r : results) {
    if (r.fps != a.fps || r.width != a.width || r.height != a.height || r.first != a.first)
      throw SceneError(r.dir + ": rendered at " + std::to_string(r.width) + "x" + std::to_string(r.height) + ", " +
                       std::to_string(r.fps) + " fps from frame " + std::to_string(r.first) + ", unlike " + a.dir +
                       " (" + std::to_string(a.width) + "x" + std::to_string(a.height) + ", " +
                       std::to_string(a.fps) + " fps from frame " + std::to_string(a.first) + ")");
    total = std::max({total, r.expected, r.written});
  }
  const int w = a.width, h = a.height;
  const int size = std::max(9, static_cast<int>(std::lround(h / 18.0))), margin = std::max(3, size / 3);
  const std::string font = font_option();
  TempDir work;
  auto text_file = [&](const std::string& name, const std::string& text) {
    const std::string path = work.path + "/" + name;
    std::ofstream(path) << text;
    return path;
  };
  // A font size no larger than `px` at which `text` fits the tile's width
  // (DejaVu Sans Bold averages about 0.62 em a character).
  auto fit = [&](const std::string& text, int px) {
    return std::max(6, std::min(px, static_cast<int>(0.92 * w / (0.62 * static_cast<double>(std::max<std::size_t>(1, text.size()))))));
  };
  auto label = [&](const std::string& file, int px, const std::string& color, const std::string& where,
                   const std::string& extra) {
    return "drawtext=" + font + "textfile='" + file + "':expansion=none:fontsize=" + std::to_string(px) +
           ":fontcolor=" + color + ":box=1:boxcolor=black@0.6:boxborderw=" + std::to_string(std::max(2, px / 4)) +
           ":" + where + extra;
  };

  std::vector<std::string> args;
  std::string graph;
  std::vector<const Result*> at(static_cast<std::size_t>(rows * columns), nullptr);
  for (const Result& r : results) at[static_cast<std::size_t>(r.row * columns + r.column)] = &r;
  int inputs = 0;
  const std::string blank = "color=c=0x262626:s=" + std::to_string(w) + "x" + std::to_string(h) + ":r=" +
                            std::to_string(a.fps) + ",trim=end_frame=" + std::to_string(total);
  for (std::size_t k = 0; k < at.size(); ++k) {
    const Result* r = at[k];
    std::string chain;
    if (r && r->written > 0) {
      std::string pattern = r->dir;
      std::size_t p = 0;
      while ((p = pattern.find('%', p)) != std::string::npos) pattern.insert(p, "%"), p += 2;
      args.insert(args.end(), {"-framerate", std::to_string(r->fps), "-start_number", std::to_string(r->first), "-i",
                               pattern + "/frame_%05d.png"});
      chain = "[" + std::to_string(inputs++) + ":v]trim=end_frame=" + std::to_string(r->written) +
              ",setpts=PTS-STARTPTS";
      if (total > r->written) chain += ",tpad=stop_mode=clone:stop=" + std::to_string(total - r->written);
    } else {
      chain = blank;
    }
    // A thin dark line along the tile's right and bottom edges parts it from its neighbours.
    if (columns > 1 || rows > 1) chain += ",drawbox=x=iw-1:y=0:w=1:h=ih:color=0x181818:t=fill,drawbox=x=0:y=ih-1:w=iw:h=1:color=0x181818:t=fill";
    if (r) {
      const std::string n = std::to_string(k);
      chain += "," + label(text_file("label" + n, r->label), fit(r->label, size), "white", "x=" + std::to_string(margin) +
                           ":y=" + std::to_string(margin), "");
      if (cost)
        // A run stopped in its first steps has no cost worth a figure: its
        // wall time is the start-up's.
        chain += "," + label(text_file("cost" + n, r->status == "ok" ? cost_text(r->ms_per_simulated_s)
                                                   : "stopped after " + std::to_string(r->steps) + " steps"),
                             size * 4 / 5, "0xd8d8d8",
                           "x=" + std::to_string(margin) + ":y=" + std::to_string(margin + size * 3 / 2), "");
      if (r->status != "ok") {
        const std::string mark = (r->status == "unstable" ? "UNSTABLE at t = " : "STOPPED at t = ") +
                                 fixed(r->simulated_s, 3) + " s";
        chain += "," + label(text_file("mark" + n, mark), fit(mark, size * 3 / 2), "0xff5040", "x=(w-text_w)/2:y=(h-text_h)/2",
                             ":enable='gte(n," + std::to_string(r->written) + ")'");
      }
    }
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
  graph += ",pad=ceil(iw/2)*2:ceil(ih/2)*2,format=yuv420p[out]\n";
  const std::string script = text_file("graph.txt", graph);

  const std::string ext = fs::path(out).extension().string();
  const std::string tmp = out + ".part" + (ext.empty() ? ".mp4" : ext);
  args.insert(args.end(), {"-filter_complex_script", script, "-map", "[out]", "-frames:v", std::to_string(total),
                           "-c:v", "libx264", "-pix_fmt", "yuv420p", "-r", std::to_string(a.fps), "-threads", "2", tmp});
  try {
    run_ffmpeg(args, work.path, out, [&](int done) {
      if (progress) progress(done, total);
    });
    if (!gif.empty()) {
      const std::string gif_tmp = gif + ".part.gif";
      try {
        run_ffmpeg({"-i", tmp, "-filter_complex",
                    "[0:v]split[a][b];[a]palettegen=stats_mode=diff[p];[b][p]paletteuse=dither=bayer:bayer_scale=3",
                    "-f", "gif", gif_tmp},
                   work.path, gif, {});
      } catch (...) {
        fs::remove(gif_tmp);
        throw;
      }
      fs::rename(gif_tmp, gif);
    }
  } catch (...) {
    fs::remove(tmp);
    throw;
  }
  fs::rename(tmp, out);
  if (progress) progress(total, total);
}

int count_frames(const std::string& dir) {
  std::error_code ec;
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.size() == 15 && name.rfind("frame_", 0) == 0 && name.compare(11, 4, ".png") == 0) ++n;
  }
  return n;
}

}  // namespace swish::cli::compare
