#pragma once
// A checked frame's verdict: the pixels against the baseline and its
// alternatives, and the simulation's state against the baseline's, so that
// a failure says which changed: "simulation identical; pixels differ: the
// renderer changed", or "simulation differs from frame N: largest knot
// displacement 3.1 mm". Where the simulation differs, the baseline's state
// is drawn again now: if that matches the baseline, the renderer did not
// change; with a physics tolerance, a frame whose state is within it passes
// when that drawing matches.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "io/image.hpp"
#include "render/image_compare.hpp"
#include "tools/snapshot/state_copy.hpp"

namespace swish::snapshot {

// An image accepted for a frame: the baseline or an alternative.
struct Candidate {
  std::string file;  // its name in the baseline folder
  io::Image image;
};

// What is known of the baseline's simulation at this frame.
struct BaselineState {
  std::uint64_t hash = 0;
  std::optional<StateCopy> copy;  // absent when the manifest names no readable state
};

enum class Physics { kUnknown, kIdentical, kWithinTolerance, kDiffers };

struct Verdict {
  bool pass = false;
  std::string line;  // "ok against frame_00004.png (...)", "FAIL simulation identical; ..."
  Physics physics = Physics::kUnknown;
  render::Comparison pixels;  // against `against`, the closest candidate
  std::string against;
  std::string physics_text;  // "simulation identical", "simulation differs from frame 4: ..."
};

class Judge {
 public:
  // `draw` draws a state now (the baseline's, to tell the renderer's part).
  // `physics_tolerance_m` < 0: none.
  // `cause`: what a picture that changed with the simulation identical is
  // blamed on: the renderer, unless the scene file, the --set list or an
  // asset is not the baseline's ("the ball_texture asset changed
  // (textures/ball.png)").
  Judge(render::Tolerance tol, std::vector<render::Rect> masks, double physics_tolerance_m,
        std::function<io::Image(const StateCopy&)> draw, std::string cause = "the renderer changed");

  // Frames in ascending order: "differs from frame N" names the first of
  // them whose state differed. `baseline` absent: a baseline without a
  // manifest, the simulation not compared.
  Verdict judge(int frame, const io::Image& actual, const StateCopy& state, std::uint64_t state_hash,
                const std::vector<Candidate>& candidates, const std::optional<BaselineState>& baseline);

  // The pixels' figures as the verdicts give them: "1.2% of pixels beyond
  // 0.02 (at most 0.05% allowed), max difference 0.34", or the SSIM's.
  std::string figures(const render::Comparison& c) const;
  // The same, short, for a caption: "0.48% beyond 0.02, max 0.2".
  std::string short_figures(const render::Comparison& c) const;

 private:
  struct Best {
    render::Comparison c;
    const Candidate* candidate = nullptr;
  };
  Best closest(const io::Image& img, const std::vector<Candidate>& candidates) const;
  std::string physics_of(int frame, const StateCopy& state, std::uint64_t hash, const BaselineState& b,
                         Physics& physics);

  render::Tolerance tol_;
  std::vector<render::Rect> masks_;
  double physics_tolerance_m_;
  std::function<io::Image(const StateCopy&)> draw_;
  std::string cause_;
  int first_differing_ = -1;
};

}  // namespace swish::snapshot
