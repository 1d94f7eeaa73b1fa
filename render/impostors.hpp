#pragma once
// The net's strings and knots as impostors: a quad per string (a tube seen
// side on) or knot (a sphere), two triangles each, carrying the frame the
// fragment shader rebuilds the surface's normal from (impostor.frag).

#include <Eigen/Core>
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

// Appends six vertices per string and per knot to `out` (cleared first).
// A string of zero length, or one seen end on, gets none.
void build_impostors(const DrawList& list, const Facing& facing, std::vector<float>& out);

}  // namespace swish::render
