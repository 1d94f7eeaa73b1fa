// swish keys [SECTION]: the scene file's keys, from the loader's key table.

#include <iostream>
#include <memory>
#include <stdexcept>

#include "scene/scene_keys.hpp"
#include "tools/swish/commands.hpp"

namespace swish::cli {

namespace {

struct KeysArgs {
  std::string section;
  bool markdown = false;
};

}  // namespace

Runner add_keys(CLI::App& app) {
  auto a = std::make_shared<KeysArgs>();
  CLI::App* cmd = app.add_subcommand(
      "keys", "Print every scene key with its type, unit, default, range and meaning (docs/scene-reference.md)");
  cmd->add_option("section", a->section, "Only this section and its sub-sections (" + scene_section_list() + ")");
  cmd->add_flag("--markdown", a->markdown, "As Markdown, every section (how docs/scene-reference.md is made)");
  return [a]() {
    if (a->markdown) {
      if (!a->section.empty()) throw SceneError("--markdown prints every section; give no SECTION with it");
      std::cout << keys_markdown();
      return kExitOk;
    }
    try {
      std::cout << describe_keys(a->section);
    } catch (const std::invalid_argument& e) {
      throw SceneError(std::string("keys: ") + e.what());
    }
    return kExitOk;
  };
}

}  // namespace swish::cli
