// swish: an off-screen animation generator for mass-spring nets and balls.

#include <filesystem>
#include <iostream>
#include <map>

#include "commands.hpp"
#include "parallel.hpp"
#include "scene_error.hpp"
#include "stability.hpp"

namespace swish::cli {

void add_scene_args(CLI::App& cmd, SceneArgs& args) {
  cmd.add_option("SCENE", args.scene, "Scene file (TOML), e.g. scenes/basket.toml")->required();
  cmd.add_option("--set", args.set, "Override a scene value, e.g. --set net.structural.damper_n_s_m=150")
      ->type_name("KEY.PATH=VALUE")
      ->allow_extra_args(false);
  cmd.add_option("--threads", args.threads, "Threads the engine may use (default: one per core); results do not depend on it")
      ->check(CLI::NonNegativeNumber);
}

std::pair<int, int> parse_size(const std::string& s) {
  const auto x = s.find('x');
  try {
    std::size_t a = 0, b = 0;
    const int w = std::stoi(s.substr(0, x), &a), h = std::stoi(s.substr(x + 1), &b);
    if (x != std::string::npos && a == x && b == s.size() - x - 1 && w >= 2 && h >= 2 && w <= 16384 && h <= 16384)
      return {w, h};
  } catch (const std::exception&) {
  }
  throw SceneError("--size " + s + ": expected WIDTHxHEIGHT, e.g. 1280x720");
}

void prepare_output_folder(const std::string& option, const std::string& dir, bool force) {
  namespace fs = std::filesystem;
  if (fs::exists(dir)) {
    if (!fs::is_directory(dir)) throw SceneError(option + " " + dir + ": exists and is not a folder");
    if (!fs::is_empty(dir) && !force)
      throw SceneError(option + " " + dir + ": the folder is not empty (use --force to write into it)");
  } else {
    fs::create_directories(dir);
  }
}

void SceneArgs::apply() const {
  if (threads > 0) swish::set_thread_count(threads);
}

}  // namespace swish::cli

int main(int argc, char** argv) {
  using namespace swish::cli;
  CLI::App app{"swish: simulate mass-spring nets catching balls, headless"};
  app.name("swish");
  app.require_subcommand(1);
  app.set_version_flag("--version", "swish 0.1.0");
  app.footer("Exit status: 0 ok, 1 stopped by the stability monitor, 2 bad input, 3 other failure, 4 snapshots differ, 130 interrupted.");
  std::map<CLI::App*, Runner> runners;
  auto add = [&](Runner (*f)(CLI::App&)) {
    Runner r = f(app);
    runners[app.get_subcommands({}).back()] = std::move(r);
  };
  add(add_check);
  add(add_simulate);
  add(add_render);
  add(add_snapshot);
  add(add_accuracy);
  add(add_compare);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kExitBadInput;
  }
  for (auto& [cmd, run] : runners) {
    if (!cmd->parsed()) continue;
    try {
      return run();
    } catch (const swish::SceneError& e) {
      std::cerr << "swish: " << e.what() << "\n";
      return kExitBadInput;
    } catch (const swish::InstabilityError& e) {
      std::cerr << "swish: " << e.what() << "\n";
      return kExitUnstable;
    } catch (const std::exception& e) {
      std::cerr << "swish: " << e.what() << "\n";
      return kExitFailure;
    }
  }
  return kExitBadInput;
}
