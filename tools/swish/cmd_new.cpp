// swish new FILE.toml --net box|goal|flat|hammock|hoop|disc|mesh: a starter scene with every
// key, from the key table (scene/starter.hpp).

#include <filesystem>
#include <iostream>
#include <memory>

#include "io/text_io.hpp"
#include "scene/starter.hpp"
#include "tools/swish/commands.hpp"
#include "tools/swish/outputs.hpp"

namespace swish::cli {

namespace {

struct NewArgs {
  std::string file, net = "box";
  bool force = false;
};

}  // namespace

Runner add_new(CLI::App& app) {
  auto a = std::make_shared<NewArgs>();
  CLI::App* cmd = app.add_subcommand(
      "new", "Write a starter scene: every section and key, commented with its unit and default, that runs as it is");
  cmd->add_option("file", a->file, "The scene file to write (.toml)")->required()->type_name("FILE.toml");
  cmd->add_option("--net", a->net,
                  "The net: box (a basket), goal (a football goal), flat (a trampoline), hammock, hoop (a "
                  "basketball hoop and backboard), disc (a round trampoline), mesh (a net from a mesh file)")
      ->check(CLI::IsMember(starter_nets()))
      ->default_val("box");
  cmd->add_flag("--force", a->force, "Replace FILE.toml if it exists");
  return [a]() {
    if (std::filesystem::exists(a->file) && !a->force)
      throw SceneError(a->file + ": exists; give --force to replace it");
    check_output_file("FILE.toml", a->file, {".toml"});
    io::write_text_whole(a->file, starter_scene(a->net));
    std::cout << "wrote " << a->file << " (" << a->net << "); try: swish render " << a->file
              << " -o frames --video out.mp4\n";
    return kExitOk;
  };
}

}  // namespace swish::cli
