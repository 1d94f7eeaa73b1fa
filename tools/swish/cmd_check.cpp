// swish check SCENE: validate a scene and print its model.

#include <iostream>
#include <memory>

#include "commands.hpp"
#include "report.hpp"
#include "scene_loader.hpp"
#include "stability.hpp"

namespace swish::cli {

Runner add_check(CLI::App& app) {
  auto args = std::make_shared<SceneArgs>();
  CLI::App* cmd = app.add_subcommand("check", "Validate a scene; print its model, effects and stable time step");
  add_scene_args(*cmd, *args);
  return [args]() {
    const Scene scene = load_scene(args->scene, args->set);
    const StabilityEstimate est = estimate_stability(scene.model);
    print_model(std::cout, scene, est);
    const std::string warn = stability_warning(scene.model, est);
    if (!warn.empty()) std::cerr << "swish check: " << warn << "\n";
    return kExitOk;
  };
}

}  // namespace swish::cli
