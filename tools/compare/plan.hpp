#pragma once
// swish compare's plan: every combination of the --vary values is one
// variant, each a `swish render` command of its own, writing its frames and
// its summary into a folder of its own.

#include <string>
#include <vector>

namespace swish::cli::compare {

// One --vary: a scene key and the values it takes.
struct Vary {
  std::string key;
  std::vector<std::string> values;
};
// "key.path=v1,v2,..." -> Vary. Throws SceneError naming the --vary.
Vary parse_vary(const std::string& spec);

// One combination: the --set list that makes it (the common --set values
// first, then one per --vary), its label ("damper 150, RK4") and a folder
// name ("03_damper_150_integrator_rk4").
struct Variant {
  std::vector<std::string> set;
  std::string label, name;
};
// Every combination, the first --vary changing slowest.
std::vector<Variant> variants(const std::vector<std::string>& base_set, const std::vector<Vary>& varies);

// What every variant renders alike.
struct RenderSpec {
  std::string swish;  // the swish program, a full path
  std::string scene;  // a full path
  double seconds = -1.0;
  int fps = 30, samples = 4;
  std::string size, gl;
  std::string memory_budget;  // --memory-budget for every render, or ""
};
// The `swish render` command of one variant, writing its frames and
// summary.json (with the variant's label) into `dir`.
std::vector<std::string> render_command(const RenderSpec& spec, const Variant& v, const std::string& dir);
// The command as one POSIX shell line (each word single-quoted when needed).
std::string shell_line(const std::vector<std::string>& argv);

}  // namespace swish::cli::compare
