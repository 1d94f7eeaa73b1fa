// swish_through: the full through-the-net grid (tools/through/through_grid.hpp),
// printed as a table of balls through per integrator and step. Exit status 1
// when any ball went through.
//
//   swish_through [FLATNET.toml] [--every N] [--only TEXT] [--list]
//
// --scene runs one scene (its first ball of radius --radius) by the same
// measures. --every N runs one throw in N (the moving-net cases always); --only runs
// the cases whose description contains TEXT; --list also prints every case
// that let a ball through.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "tools/through/through_grid.hpp"

int main(int argc, char** argv) {
  using namespace swish;
  std::string path = SWISH_SOURCE_DIR "/tests/engine/data/flatnet.toml";
  int every = 1;
  bool list = false;
  std::string only, scene;
  std::vector<std::string> sets;
  double radius = 0.1;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--scene" && i + 1 < argc)
      scene = argv[++i];
    else if (a == "--set" && i + 1 < argc)
      sets.emplace_back(argv[++i]);
    else if (a == "--radius" && i + 1 < argc)
      radius = std::atof(argv[++i]);
    else if (a == "--every" && i + 1 < argc)
      every = std::max(1, std::atoi(argv[++i]));
    else if (a == "--list")
      list = true;
    else if (a == "--only" && i + 1 < argc)
      only = argv[++i];
    else if (a == "--help" || a == "-h") {
      std::puts(
          "usage: swish_through [FLATNET.toml] [--every N] [--only TEXT] [--list]\n"
          "       swish_through --scene SCENE [--set KEY=VALUE]... [--radius R]");
      return 0;
    } else
      path = a;
  }
  if (!scene.empty()) {
    // One scene of one ball: through, how deep past the surface, when.
    const through::Result r = through::run_scene(scene, sets, radius, false);
    std::printf("%s: %s; deepest past the surface %.1f mm at t = %.3f s%s%s\n", scene.c_str(),
                r.through ? "THROUGH" : "not through", 1e3 * r.deepest_m, r.deepest_t_s,
                r.diagnosed ? "; stopped: " : "", r.message.c_str());
    return r.through || r.deepest_m > through::kSinkTolerance ? 1 : 0;
  }
  struct Row {
    int runs = 0, through = 0, sank = 0, diagnosed = 0, skipped = 0;
    double deepest = 0.0;
    double seconds = 0.0;
  };
  std::map<std::pair<int, double>, Row> rows;
  const auto cases = through::grid(every);
  int done = 0;
  for (const through::Case& c : cases) {
    if (!only.empty() && through::describe(c).find(only) == std::string::npos) continue;
    const auto t0 = std::chrono::steady_clock::now();
    const through::Result r = through::run(path, c);
    Row& row = rows[{static_cast<int>(c.integrator), c.dt_s}];
    row.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ++row.runs;
    row.through += r.through;
    row.diagnosed += r.diagnosed;
    row.skipped += r.skipped;
    // Past the surface at a step's end and back: as wrong as through.
    const bool sank = !r.through && r.deepest_m > through::kSinkTolerance;
    row.sank += sank;
    row.deepest = std::max(row.deepest, r.deepest_m);
    if (sank && list)
      std::printf("SANK %.1f mm past the surface at t = %.3f s: %s\n", 1e3 * r.deepest_m, r.deepest_t_s,
                  through::describe(c).c_str());
    if (r.diagnosed && list) std::printf("DIAGNOSED: %s\n  %s\n", through::describe(c).c_str(), r.message.c_str());
    if (r.through && list) {
      std::printf("THROUGH at t = %.3f s: %s\n ", r.through_t_s, through::describe(c).c_str());
      for (const std::string& o : through::overrides(c)) std::printf(" --set '%s'", o.c_str());
      std::printf("\n");
    }
    if (++done % 100 == 0) std::fprintf(stderr, "\r%d / %zu", done, cases.size());
  }
  std::fprintf(stderr, "\n");
  std::printf("%-18s %8s %6s %8s %6s %10s %10s %10s %8s\n", "integrator", "dt_s", "runs", "through", "sank",
              "deepest_mm", "diagnosed", "unstable", "wall_s");
  int through = 0;
  for (const auto& [key, row] : rows) {
    std::printf("%-18s %8.5f %6d %8d %6d %10.1f %10d %10d %8.1f\n", integrator_name(static_cast<Integrator>(key.first)),
                key.second, row.runs, row.through, row.sank, 1e3 * row.deepest, row.diagnosed, row.skipped,
                row.seconds);
    through += row.through + row.sank;
  }
  return through == 0 ? 0 : 1;
}
