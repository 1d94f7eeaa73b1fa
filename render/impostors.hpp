#pragma once
// The net's strings and knots as impostors: a quad per string (a tube seen
// side on) or knot (a sphere), four corners drawn as two triangles by an
// index list (so each corner is shaded once: llvmpipe's vertex stage was a
// third of the strings' pass at 320 x 180), carrying the frame the fragment
// shader rebuilds the surface's normal from (impostor.frag).

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "render/draw_list.hpp"

namespace swish::render {

// Per vertex: position (3), the frame e1, e2, e3 (3 each; each the radius
// long: e1 across, e2 a knot's up (a string's is zero), e3 towards the eye,
// so that the surface point is the quad's point + e3 sqrt(1 - x^2 - y^2)),
// the quad coordinate (2: x across, y along a knot's up; a string's y is 0),
// the colour (3) and the radius a knot shrinks to while strings are thin (1;
// 0 for strings and frame joints).
inline constexpr int kImpostorFloats = 18;

// Which way the quads face: towards a point (the eye), or against a
// direction (the sun, for the shadow map).
struct Facing {
  Eigen::Vector3f toward;  // the eye, or the direction towards the light (normalised)
  bool directional = false;
};

// Appends four corners per string and per knot to `out` (cleared first),
// in turn around the quad (coord (-1, -1), (1, -1), (1, 1), (-1, 1); a
// string's y is 0 throughout). A string of zero length, or one seen end
// on, gets none.
//
// Which of them: all (the shadow map), the frame's joints (knots that never
// shrink, drawn with the solid scene) or the net (its strings and knots,
// drawn last, blended over it: every knot of the net first, then its
// strings).
enum class ImpostorSet { kAll, kJoints, kNet };
// Returns how many knots' quads it appended.
std::size_t build_impostors(const DrawList& list, const Facing& facing, std::vector<float>& out,
                            ImpostorSet which = ImpostorSet::kAll);

// The triangles of `quads` quads of four corners each: (0, 1, 2) and
// (0, 2, 3) of every quad, facing the same way as its corners run.
std::vector<std::uint32_t> quad_triangles(std::size_t quads);

}  // namespace swish::render
