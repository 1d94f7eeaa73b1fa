#include "tools/snapshot/verdict.hpp"

#include <iomanip>
#include <sstream>
#include <utility>

namespace swish::snapshot {

namespace {

std::string percent(double f) {
  std::ostringstream o;
  o << std::setprecision(3) << 100.0 * f << "%";
  return o.str();
}

std::string number(double v, int digits) {
  std::ostringstream o;
  o << std::setprecision(digits) << v;
  return o.str();
}

}  // namespace

Judge::Judge(render::Tolerance tol, std::vector<render::Rect> masks, double physics_tolerance_m,
             std::function<io::Image(const StateCopy&)> draw, std::string cause)
    : tol_(tol),
      masks_(std::move(masks)),
      physics_tolerance_m_(physics_tolerance_m),
      draw_(std::move(draw)),
      cause_(std::move(cause)) {}

std::string Judge::short_figures(const render::Comparison& c) const {
  if (!c.same_size) return "another size";
  const std::string first = tol_.metric == render::Metric::kSsim
                                ? "worst tile's SSIM " + number(c.ssim_worst_tile, 4)
                                : percent(c.fraction_beyond) + " beyond " + number(tol_.channel, 3);
  return first + ", max " + number(c.max_diff, 2);
}

std::string Judge::figures(const render::Comparison& c) const {
  if (!c.same_size) return "a frame of another size";
  std::string out;
  if (tol_.metric == render::Metric::kSsim)
    out = "worst tile's SSIM " + number(c.ssim_worst_tile, 4) + ", " + number(tol_.min_ssim, 4) + " needed (mean " +
          number(c.ssim, 6) + "), " + percent(c.fraction_beyond) + " of pixels beyond " + number(tol_.channel, 3);
  else
    out = percent(c.fraction_beyond) + " of pixels beyond " + number(tol_.channel, 3) + ", " + percent(tol_.fraction) +
          " allowed";
  out += "; max difference " + number(c.max_diff, 3);
  if (!masks_.empty()) out += ", " + std::to_string(masks_.size()) + (masks_.size() == 1 ? " mask" : " masks");
  return out;
}

Judge::Best Judge::closest(const io::Image& img, const std::vector<Candidate>& candidates) const {
  Best best;
  for (const Candidate& cand : candidates) {
    const render::Comparison c = render::compare(cand.image, img, tol_, masks_);
    const bool better =
        !best.candidate || (c.same_size && !best.c.same_size) ||
        (c.same_size && (tol_.metric == render::Metric::kSsim ? c.ssim_worst_tile > best.c.ssim_worst_tile
                                                              : c.fraction_beyond < best.c.fraction_beyond));
    if (better) best = {c, &cand};
    if (c.pass) break;
  }
  return best;
}

std::string Judge::physics_of(int frame, const StateCopy& state, std::uint64_t hash, const BaselineState& b,
                              Physics& physics) {
  if (hash == b.hash) {
    physics = Physics::kIdentical;
    return "simulation identical";
  }
  if (first_differing_ < 0) first_differing_ = frame;
  std::string from = "simulation differs from frame " + std::to_string(first_differing_);
  if (first_differing_ != frame) from += " on; here";
  physics = Physics::kDiffers;
  if (!b.copy) return from + " (the baseline's state file is missing: how far cannot be said)";
  const Displacement d = displacement(*b.copy, state);
  const std::string text = describe(d, *b.copy, state);
  if (physics_tolerance_m_ >= 0.0 && d.same_counts && d.largest_m() <= physics_tolerance_m_) {
    physics = Physics::kWithinTolerance;
    return "simulation within " + length_text(physics_tolerance_m_) + " of the baseline's (" + text + ")";
  }
  if (physics_tolerance_m_ >= 0.0) from += " beyond " + length_text(physics_tolerance_m_);
  return from + ": " + text;
}

Verdict Judge::judge(int frame, const io::Image& actual, const StateCopy& state, std::uint64_t state_hash,
                     const std::vector<Candidate>& candidates, const std::optional<BaselineState>& baseline) {
  Verdict v;
  if (candidates.empty()) {
    v.line = "FAIL no baseline image";
    return v;
  }
  const Best best = closest(actual, candidates);
  v.pixels = best.c;
  v.against = best.candidate ? best.candidate->file : "";
  v.physics_text = baseline ? physics_of(frame, state, state_hash, *baseline, v.physics)
                            : "simulation not compared (the baseline has no manifest: --update records one)";
  const std::string pixels = figures(best.c) + " against " + v.against;
  if (best.c.pass) {
    v.pass = true;
    v.line = "ok against " + v.against + " (" + figures(best.c) + ")";
    if (v.physics == Physics::kDiffers || v.physics == Physics::kWithinTolerance)
      v.line += "; " + v.physics_text + ", not visibly";
    return v;
  }
  if (v.physics == Physics::kIdentical) {
    v.line = "FAIL simulation identical; pixels differ: " + cause_ + ": " + pixels;
    return v;
  }
  if (v.physics == Physics::kUnknown || !baseline->copy) {
    v.line = "FAIL " + v.physics_text + "; pixels: " + pixels;
    return v;
  }
  // The simulation moved: does the baseline's state, drawn now, still look as it did?
  const Best redrawn = closest(draw_(*baseline->copy), candidates);
  const std::string renderer =
      redrawn.c.pass
          ? "the baseline's state drawn now matches " + redrawn.candidate->file + ": the renderer did not change"
          : "the baseline's state drawn now differs from " + redrawn.candidate->file + " too (" + figures(redrawn.c) +
                "): the renderer changed as well";
  if (v.physics == Physics::kWithinTolerance && redrawn.c.pass) {
    v.pass = true;
    v.line = "ok: " + v.physics_text + ", and " + renderer;
    return v;
  }
  v.line = "FAIL " + v.physics_text + "; pixels: " + pixels + "; " + renderer;
  return v;
}

}  // namespace swish::snapshot
