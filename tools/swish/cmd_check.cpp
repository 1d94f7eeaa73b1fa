// swish check SCENE: validate a scene and print its model.

#include <algorithm>
#include <iostream>
#include <memory>

#include "engine/probe.hpp"
#include "engine/stable_step.hpp"
#include "render/scene_assets.hpp"
#include "scene/scene_loader.hpp"
#include "tools/swish/commands.hpp"
#include "tools/swish/report.hpp"

namespace swish::cli {

Runner add_check(CLI::App& app) {
  auto args = std::make_shared<SceneArgs>();
  auto probe_s = std::make_shared<double>(3.0);
  auto knots = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand("check", "Validate a scene; print its model, effects and stable time step");
  add_scene_args(*cmd, *args);
  cmd->add_option("--probe", *probe_s,
                  "Also estimate the stable step at the states a run reaches: simulate this many seconds "
                  "(at most the scene's duration) under implicit Euler and keep the worst; 0: at rest only")
      ->default_val(3.0)
      ->check(finite_number(0.0, 1e9));
  cmd->add_flag("--knots", *knots,
                "List the net's knots instead: index, position at rest (m), pinned, and the named sets each "
                "belongs to (what net.pins, net.pin_knots and frame.edges choose among), as CSV");
  return [args, probe_s, knots]() {
    args->apply();
    const Scene scene = load_scene_warned(args->scene, args->set);
    if (*knots) {
      print_knots(std::cout, scene);
      return kExitOk;
    }
    check_run_size(scene, scene.duration_s, "");
    const double seconds = std::min(*probe_s, scene.duration_s);
    Scene probe = scene;
    probe.model.integrator = Integrator::kImplicitEuler;
    check_run_size(probe, seconds, "--probe " + num(*probe_s));
    // The assets are checked as render checks them (without a GL context:
    // the largest texture is llvmpipe's).
    render::load_scene_assets(scene);
    const StabilityEstimate est =
        seconds > 0.0 ? probe_stability(scene.model, seconds) : estimate_stability(scene.model);
    print_model(std::cout, scene, est);
    const LocalGlobalReport lg = local_global_report(scene.model);
    print_local_global(std::cout, scene.model, lg);
    for (const std::string& warn : {stability_warning(scene.model, est), local_global_warning(scene.model, lg)})
      if (!warn.empty()) std::cerr << "swish check: " << warn << "\n";
    return kExitOk;
  };
}

}  // namespace swish::cli
