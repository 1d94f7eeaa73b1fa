// swish_through: the full through-the-net grid (tools/through/through_grid.hpp),
// printed as a table of balls through per integrator and step. Exit status 1
// when any ball went through.
//
//   swish_through [FLATNET.toml] [--every N] [--only TEXT] [--except TEXT] [--list]
//
// --scene runs one scene (its first ball of radius --radius) by the same
// measures. --every N runs one throw in N (the moving-net cases always); --only runs
// the cases whose description contains TEXT, --except the others; --list also
// prints every case that let a ball through.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "tools/through/through_grid.hpp"

namespace {

using namespace swish;

struct Args {
  std::string path = SWISH_SOURCE_DIR "/tests/engine/data/flatnet.toml";
  int every = 1;
  bool list = false, help = false;
  std::string only, except, scene;
  std::vector<std::string> sets;
  double radius = 0.1;
};

Args parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string s = argv[i];
    if (s == "--scene" && i + 1 < argc)
      a.scene = argv[++i];
    else if (s == "--set" && i + 1 < argc)
      a.sets.emplace_back(argv[++i]);
    else if (s == "--radius" && i + 1 < argc)
      a.radius = std::atof(argv[++i]);
    else if (s == "--every" && i + 1 < argc)
      a.every = std::max(1, std::atoi(argv[++i]));
    else if (s == "--list")
      a.list = true;
    else if (s == "--only" && i + 1 < argc)
      a.only = argv[++i];
    else if (s == "--except" && i + 1 < argc)
      a.except = argv[++i];
    else if (s == "--help" || s == "-h")
      a.help = true;
    else
      a.path = s;
  }
  return a;
}

struct Row {
  int runs = 0, through = 0, sank = 0, diagnosed = 0, skipped = 0;
  double deepest = 0.0;
  double seconds = 0.0;
};

// One case into its row, and what --list prints of it.
void count(const Args& a, const through::Case& c, const through::Result& r, double seconds, Row& row) {
  row.seconds += seconds;
  ++row.runs;
  row.through += r.through;
  row.diagnosed += r.diagnosed;
  row.skipped += r.skipped;
  // Past the surface at a step's end and back: as wrong as through.
  const bool sank = !r.through && r.deepest_m > through::kSinkTolerance;
  row.sank += sank;
  row.deepest = std::max(row.deepest, r.deepest_m);
  if (!a.list) return;
  if (sank)
    std::printf("SANK %.1f mm past the surface at t = %.3f s: %s\n", 1e3 * r.deepest_m, r.deepest_t_s,
                through::describe(c).c_str());
  if (r.diagnosed) std::printf("DIAGNOSED: %s\n  %s\n", through::describe(c).c_str(), r.message.c_str());
  if (r.through) {
    std::printf("THROUGH at t = %.3f s: %s\n ", r.through_t_s, through::describe(c).c_str());
    for (const std::string& o : through::overrides(c)) std::printf(" --set '%s'", o.c_str());
    std::printf("\n");
  }
}

// The grid's table; the runs that went through or sank.
int print_table(const std::map<std::pair<int, double>, Row>& rows) {
  std::printf("%-18s %8s %6s %8s %6s %10s %10s %10s %8s\n", "integrator", "dt_s", "runs", "through", "sank",
              "deepest_mm", "diagnosed", "unstable", "wall_s");
  int bad = 0;
  for (const auto& [key, row] : rows) {
    std::printf("%-18s %8.5f %6d %8d %6d %10.1f %10d %10d %8.1f\n", integrator_name(static_cast<Integrator>(key.first)),
                key.second, row.runs, row.through, row.sank, 1e3 * row.deepest, row.diagnosed, row.skipped,
                row.seconds);
    bad += row.through + row.sank;
  }
  return bad;
}

}  // namespace

int main(int argc, char** argv) {
  const Args a = parse(argc, argv);
  if (a.help) {
    std::puts(
        "usage: swish_through [FLATNET.toml] [--every N] [--only TEXT] [--except TEXT] [--list]\n"
        "       swish_through --scene SCENE [--set KEY=VALUE]... [--radius R]");
    return 0;
  }
  if (!a.scene.empty()) {
    // One scene of one ball: through, how deep past the surface, when.
    const through::Result r = through::run_scene(a.scene, a.sets, a.radius, false);
    std::printf("%s: %s; deepest past the surface %.1f mm at t = %.3f s%s%s\n", a.scene.c_str(),
                r.through ? "THROUGH" : "not through", 1e3 * r.deepest_m, r.deepest_t_s,
                r.diagnosed ? "; stopped: " : "", r.message.c_str());
    return r.through || r.deepest_m > through::kSinkTolerance ? 1 : 0;
  }
  std::map<std::pair<int, double>, Row> rows;
  const auto cases = through::grid(a.every);
  int done = 0;
  for (const through::Case& c : cases) {
    const std::string what = through::describe(c);
    if (!a.only.empty() && what.find(a.only) == std::string::npos) continue;
    if (!a.except.empty() && what.find(a.except) != std::string::npos) continue;
    const auto t0 = std::chrono::steady_clock::now();
    const through::Result r = through::run(a.path, c);
    count(a, c, r, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
          rows[{static_cast<int>(c.integrator), c.dt_s}]);
    if (++done % 100 == 0) std::fprintf(stderr, "\r%d / %zu", done, cases.size());
  }
  std::fprintf(stderr, "\n");
  return print_table(rows) == 0 ? 0 : 1;
}
