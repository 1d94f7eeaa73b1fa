#pragma once
// Nets woven from faces: the cylinder's and the disc's builders and an
// imported mesh all give a NetMesh (knots and their triangles and quads),
// and weave_mesh makes its springs, cells and named knot sets by one rule
// (Provot 1995, as nets-and-obstacles.md states it):
// - structural: one spring per edge;
// - quads: shear across both diagonals; bending from a knot to the one two
//   steps along the same grid line (through a knot where the line goes
//   straight on: an edge whose one partner at that knot shares no face);
// - triangles: one spring across each edge two triangles share, between
//   their far corners, taking the shear or the bending constants.
// A quad grid in the flat net's order weaves the flat net's springs, in its
// order (each kind sorted by first knot up and second knot down, as the
// flat net's grid gives them), and its cells.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "engine/model.hpp"

namespace swish {

// Knots and faces; a face is a triangle (corner 3 is -1) or a quad, its
// corners in order round it.
struct NetMesh {
  Eigen::Matrix3Xd x;
  std::vector<std::array<std::int32_t, 4>> faces;
  std::size_t quads() const;
};

// Which constants a triangle pair's flap spring takes.
enum class FlapKind { kShear, kBending };

// Named sets of knots (pins choose among them), in order of their names.
using KnotSets = std::vector<std::pair<std::string, std::vector<std::int32_t>>>;

struct WovenMesh {
  std::array<SpringSet, kSpringKinds> springs;  // coefficients left 0: the caller's
  std::vector<std::array<std::int32_t, 3>> cells;
  // The open boundary's loops, each in order round it (its edges as its
  // faces run), loops in order of their lowest knot.
  std::vector<std::vector<std::int32_t>> loops;
  std::size_t flaps = 0, grid_bends = 0;  // springs each rule gave
};

// Throws std::invalid_argument saying what is wrong (a corner out of range,
// a face with a repeated corner, a degenerate face, an edge of more than two
// faces) and where (the face, the knots and their positions).
WovenMesh weave_mesh(const NetMesh& mesh, FlapKind flaps, const std::array<bool, kSpringKinds>& enabled);

// An imported mesh made ready for weaving: vertices closer than `weld_m`
// joined (each takes the first one's position), vertices in no face left
// out, knots numbered by position (x, then y, then z: the same mesh in any
// file format or vertex order gives the same numbers, and a flat grid
// gives the flat net's), faces started at their lowest knot (their turn
// kept) and sorted. `dropped` counts the vertices left out.
NetMesh weld_mesh(const NetMesh& raw, double weld_m, std::size_t* dropped = nullptr);

}  // namespace swish
