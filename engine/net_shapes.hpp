#pragma once
// The round nets' knots and faces, for weave_mesh: a cylinder, frustum or
// cone about a vertical axis (a hoop's net), and a disc (a round
// trampoline). Each also names its knot sets for pins.

#include "engine/net_builder.hpp"
#include "engine/net_mesh.hpp"

namespace swish {

// Rings of points[0] knots around, points[1] rings from the top ring (its
// centre at spec.origin_m, radius radius_m) down length_m to the bottom
// ring (bottom_radius_m; 0 makes a cone, its tip one knot); knot k of ring r
// is r * around + k, at angle 2 pi k / around from +x towards +z. Closed at
// the bottom, rings inwards at about the rings' spacing close it at a centre
// knot. Sets: "top", "bottom" (the bottom ring, or the tip); "border" comes
// with the loops (add_loop_sets).
NetMesh cylinder_mesh(const NetSpec& spec, KnotSets& sets);

// In rings: knot 0 at the centre, then points[0] rings of points[1] knots
// each outwards to radius_m. On a grid: points[0] knots across the
// diameter in x and in z, those inside the circle kept (x outer, z inner, as
// a flat net numbers them). Sets: "centre" (the knot nearest the centre);
// "border" comes with the loops.
NetMesh disc_mesh(const NetSpec& spec, KnotSets& sets);

// The knots on a net's open edges as the set "border"; with `each`, also
// each loop as "loop_0", "loop_1", ... (in order of their lowest knot),
// and "top_loop" and "bottom_loop" (the loops highest and lowest on
// average), as a mesh has them.
void add_loop_sets(const Eigen::Matrix3Xd& x, const std::vector<std::vector<std::int32_t>>& loops, bool each,
                   KnotSets& sets);

}  // namespace swish
